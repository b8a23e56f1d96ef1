// The nightly pieces that are not the history database: the nightly sweeps of a scenario file, the
// dt sweep's observed order, progress lines, and the report's kept trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/history/nightly.h"
#include "harness/run/progress.h"
#include "harness/report/report_data.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace {

using namespace demcheck;
namespace fs = std::filesystem;

// A head-on Hooke impact on a plate, e = 0.5, with an e sweep and a nightly range.
std::string swept() {
  return test::ScenarioText(test::kSphereOnPlate)
      .set("run.models", "[\"hooke\"]")
      .set("run.dt", "2e-5")
      .set("run.duration", "0.05")
      .add("run.record_every", "5")
      .set("bodies.ball.position", "[0, 0, 0.505]")
      .append("\n[sweep]\n"
              "name = \"e\"\n"
              "target = \"materials.bead.restitution\"\n"
              "values = [0.3, 0.5]\n"
              "nightly_ranges = [ { from = 0.4, to = 0.41, step = 0.005 } ]\n"
              "digits = 1\n"
              "nightly_digits = 3\n");
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(NightlySweep, NightlyRangesOnlyInTheNightlyRunWithTheirDigits) {
  const Scenario plain = parse_scenario(swept(), "swept.toml");
  ASSERT_EQ(plain.cases.size(), 2u);
  EXPECT_EQ(plain.cases[0].label, "e=0.3");
  ScenarioOptions nightly;
  nightly.nightly = true;
  const Scenario extended = parse_scenario(swept(), "swept.toml", nightly);
  ASSERT_EQ(extended.cases.size(), 5u);  // 0.3, 0.4, 0.405, 0.41, 0.5
  EXPECT_EQ(extended.cases[0].label, "e=0.300");
  EXPECT_EQ(extended.cases[2].label, "e=0.405");
  EXPECT_EQ(extended.cases[4].label, "e=0.500");
}

TEST(NightlySweep, BadNightlyRangeIsAnErrorEvenOutsideTheNightlyRun) {
  const std::string text = test::ScenarioText(swept()).replace("step = 0.005", "step = -1");
  try {
    parse_scenario(text, "bad.toml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("nightly_ranges"), std::string::npos) << e.what();
  }
}

// Semi-implicit Euler: e' converges at first order or better; the contact time (interpolated between
// frames of fixed times) at about second order. Bounds wide enough for round-off, tight enough to
// catch a dt that is not actually refined (order 0 or NaN).
TEST(DtSweep, ObservedOrderOfTheImpactIsFirstOrderOrBetter) {
  const Scenario s = parse_scenario(swept(), "swept.toml");
  const std::vector<Row> rows = dt_sweep_rows({s}, 2);
  const Row* order_e = nullptr;
  int at_dt = 0;
  for (const Row& r : rows) {
    EXPECT_EQ(r.status, "info") << r.metric;
    EXPECT_EQ(r.code, "solver");
    if (r.metric == "order_e_out") order_e = &r;
    if (r.case_label == "e=0.5 dt=1e-05" && r.metric == "e_out") ++at_dt;
  }
  EXPECT_EQ(at_dt, 1);  // the last case (e = 0.5) at dt / 2
  ASSERT_NE(order_e, nullptr);
  EXPECT_EQ(order_e->case_label, "e=0.5 dt sweep");
  EXPECT_EQ(order_e->reference, "first order");
  EXPECT_GT(order_e->value, 0.8) << order_e->note;
  EXPECT_LT(order_e->value, 3.0) << order_e->note;
}

TEST(Progress, LineCountsCasesPerCodeAndEstimatesWhatIsLeft) {
  std::FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  Progress p(sink, false, 0.0, 0.0);
  p.expect("solver", 10, 1.0);
  p.expect("yade", 100, 9.0);
  p.done("solver", 10, 1.0);
  const std::string line = p.line();
  EXPECT_NE(line.find("10/110 cases"), std::string::npos) << line;
  EXPECT_NE(line.find("solver 10/10"), std::string::npos) << line;
  EXPECT_NE(line.find("yade 0/100"), std::string::npos) << line;
  EXPECT_NE(line.find("s left"), std::string::npos) << line;  // 1 of 10 cost units done
  p.finish();
  std::rewind(sink);
  char buffer[256] = {};
  ASSERT_NE(std::fgets(buffer, sizeof buffer, sink), nullptr);
  EXPECT_EQ(std::string(buffer).rfind("progress: ", 0), 0u) << buffer;  // not a terminal: plain lines
  std::fclose(sink);
}

TEST(ReportData, KeptTrajectoryIsThinnedKeepingFirstAndLastFrames) {
  Scenario s = parse_scenario(swept(), "swept.toml");
  s.test = "rolling";  // a test whose trajectories the report keeps
  for (Case& c : s.cases) c.kind = TestKind{"rolling"};
  std::vector<std::vector<CodeResults>> matrix(1, std::vector<CodeResults>(1));
  CodeResults& code = matrix[0][0];
  code.code = "lammps";
  code.variant = "naive";
  code.results.resize(s.cases.size());
  constexpr std::size_t kFrames = 1234;
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    CaseResult& r = code.results[k];
    r.source = &s.cases[k];
    r.run.status = k == 0 ? "ok" : "failed";  // only ok runs are kept
    r.run.trajectory.body_names = {"ball", "floor"};
    for (std::size_t f = 0; f < kFrames; ++f) {
      Frame frame;
      frame.time = static_cast<double>(f) * 1e-3;
      frame.bodies.resize(2);
      r.run.trajectory.frames.push_back(frame);
    }
  }
  const fs::path dir = fs::temp_directory_path() / ("demcheck_report_data_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_report_data({s}, matrix, dir.string());
  const nlohmann::json index = nlohmann::json::parse(read(dir / "data" / "index.json"));
  ASSERT_EQ(index["trajectories"].size(), 1u);
  const nlohmann::json& t = index["trajectories"][0];
  EXPECT_EQ(t["code"], "lammps");
  EXPECT_EQ(t["variant"], "naive");
  EXPECT_EQ(t["moving_body"], "ball");
  EXPECT_EQ(t["bodies"], "data/rolling/lammps__naive_/hooke_e_0.3.csv");
  EXPECT_EQ(t["plate_normal"], nlohmann::json::array({0.0, 0.0, 1.0}));
  std::istringstream csv(read(dir / t["bodies"].get<std::string>()));
  std::string line, first, last;
  std::size_t lines = 0;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    if (lines == 0) first = line;
    last = line;
    ++lines;
  }
  EXPECT_LE(lines / 2, kReportMaxFrames);  // two bodies per frame
  EXPECT_GT(lines / 2, kReportMaxFrames / 2);
  EXPECT_EQ(first.rfind("0,ball,", 0), 0u) << first;
  EXPECT_EQ(last.rfind("1.2330000000000001,floor,", 0), 0u) << last;  // the last frame, t = 1233 ms
  fs::remove_all(dir);
}

}  // namespace
