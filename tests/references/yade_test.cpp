// references/yade: the generated script (golden file), the output parser (captured output), the
// runner's failure modes (missing binary, crashing binary) and one short end-to-end YADE run.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "demcheck/harness/observables.h"
#include "demcheck/harness/scenario.h"
#include "demcheck/core/subprocess.h"
#include "demcheck/yade/yade.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

bool regenerate() {
  const char* v = std::getenv("DEMCHECK_REGENERATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

// Compares with tests/data/yade/<name>, or rewrites it under DEMCHECK_REGENERATE_GOLDEN=1.
void expect_golden(const std::string& name, const std::string& actual) {
  const fs::path path = fs::path(DEMCHECK_TEST_DATA) / "yade" / name;
  if (regenerate()) {
    fs::create_directories(path.parent_path());
    write_file(path, actual);
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " is missing: run with DEMCHECK_REGENERATE_GOLDEN=1";
  EXPECT_TRUE(read_file(path) == actual) << path << " differs from the generated text";
}

// A small group: the Hertz head-on impact of test 3 at e = 0.5 and e = 1 (two scenes: damped, undamped).
std::vector<Case> small_impact_group(double dt) {
  const Scenario s = load_scenario(std::string(DEMCHECK_SCENARIO_DIR) + "/3_normal_impact.toml");
  std::vector<Case> group;
  for (const Case& c : s.cases)
    if (c.model == NormalModel::hertz && (c.label == "e=0.500" || c.label == "e=1.000")) group.push_back(c);
  for (Case& c : group) {
    c.dt = dt;
    c.duration = 0.03;  // 2.5 ms of approach, ~20 ms of contact
  }
  return group;
}

class EnvironmentOverride {
 public:
  EnvironmentOverride(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~EnvironmentOverride() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("demcheck-yade-test-" + name);
  fs::remove_all(p);
  return p;
}

TEST(Yade, ScriptMatchesGoldenFile) {
  const std::vector<Case> group = small_impact_group(1e-4);
  ASSERT_EQ(group.size(), 2u);
  expect_golden("normal_impact_hertz_script.py", yade::make_script(group));
}

TEST(Yade, MapsOnlyWhatYadeHas) {
  const Scenario sliding = load_scenario(std::string(DEMCHECK_SCENARIO_DIR) + "/5_sliding.toml");
  for (const Case& c : sliding.cases) EXPECT_FALSE(yade::map_case(c).available) << c.label;
  const Scenario spinning = load_scenario(std::string(DEMCHECK_SCENARIO_DIR) + "/7_spinning.toml");
  for (const Case& c : spinning.cases) {
    const yade::CaseMapping m = yade::map_case(c);
    EXPECT_EQ(m.available, c.model == NormalModel::hooke) << to_string(c.model) << ": " << m.reason;
    if (m.available) {
      EXPECT_EQ(m.law, "cohfrict");
    }
  }
}

TEST(Yade, ParsesCapturedOutput) {
  // trajectories.bin of the golden script's group, captured from a real run (regenerated with the
  // golden files when yade is present).
  const std::vector<Case> group = small_impact_group(1e-4);
  const fs::path captured = fs::path(DEMCHECK_TEST_DATA) / "yade" / "normal_impact_hertz_trajectories.bin";
  if (regenerate() && !find_in_path("yade").empty()) {
    const fs::path dir = scratch("capture");
    const ReferenceContext context{dir.string(), 120.0};
    const std::vector<RunOutput> runs = yade::reference_code().run_group(group, context);
    ASSERT_EQ(runs[0].status, "ok") << runs[0].log;
    fs::copy_file(dir / "trajectories.bin", captured, fs::copy_options::overwrite_existing);
  }
  const yade::ParsedOutput parsed = yade::parse_output(read_file(captured), group);
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  for (std::size_t k = 0; k < group.size(); ++k) {
    const Trajectory& t = parsed.trajectories[k];
    ASSERT_EQ(t.frames.size(), yade::expected_frames(group[k]));
    ASSERT_EQ(t.body_names, (std::vector<std::string>{"left", "right"}));
    EXPECT_DOUBLE_EQ(t.frames.front().time, 0.0);
    EXPECT_DOUBLE_EQ(t.frames.front().bodies[0].velocity.z(), 1.0);  // launched at +-1 m/s
    bool touched = false;
    for (const Frame& f : t.frames)
      for (const ContactSample& s : f.contacts) {
        touched = true;
        EXPECT_EQ(s.body_i, 0);
        EXPECT_EQ(s.body_j, 1);
        EXPECT_NEAR(s.normal.z(), 1.0, 1e-12);         // from left (i) to right (j)
        EXPECT_GE(s.normal_force.z(), 0.0);            // repulsive on j; YADE clamps F_n >= 0
      }
    EXPECT_TRUE(touched);
  }
  // A truncated file is an error, not a shorter trajectory.
  const std::string bytes = read_file(captured);
  EXPECT_FALSE(yade::parse_output(bytes.substr(0, bytes.size() - 8), group).error.empty());
}

TEST(Yade, MissingBinaryIsUnavailable) {
  EnvironmentOverride env("DEMCHECK_YADE", "not-a-binary");
  const std::vector<RunOutput> runs =
      yade::reference_code().run_group(small_impact_group(1e-4), {scratch("missing").string(), 10.0});
  for (const RunOutput& r : runs) {
    EXPECT_EQ(r.status, "unavailable");
    EXPECT_NE(r.log.find("not-a-binary not found"), std::string::npos) << r.log;
  }
}

TEST(Yade, CrashingBinaryFailsWithLogPath) {
  const fs::path dir = scratch("crash");
  fs::create_directories(dir);
  const fs::path fake = dir / "fake-yade";
  write_file(fake, "#!/bin/sh\necho 'fake yade: giving up' >&2\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  EnvironmentOverride env("DEMCHECK_YADE", fake.string());
  const std::vector<RunOutput> runs =
      yade::reference_code().run_group(small_impact_group(1e-4), {(dir / "group").string(), 10.0});
  for (const RunOutput& r : runs) {
    EXPECT_EQ(r.status, "failed");
    EXPECT_NE(r.log.find((dir / "group" / "yade.log").string()), std::string::npos) << r.log;
    EXPECT_NE(r.log.find((dir / "group" / "script.py").string()), std::string::npos) << r.log;
  }
}

TEST(Yade, EndToEndHertzRestitution) {
  if (find_in_path("yade").empty()) GTEST_SKIP() << "yade not installed";
  // dt = 1e-4 s (10x the paper's): ~200 steps per contact. Only e = 0.5: at this coarse step YADE's
  // damping is unstable for the e = 0 floor en = 1e-6 (e' = 6.9; at dt = 1e-5 it gives 9e-7).
  std::vector<Case> group = small_impact_group(1e-4);
  group.pop_back();
  ASSERT_EQ(group.front().label, "e=0.500");
  const std::vector<RunOutput> runs =
      yade::reference_code().run_group(group, {scratch("e2e").string(), 120.0});
  ASSERT_EQ(runs[0].status, "ok") << runs[0].log;
  const Observables o = extract_observables(group[0], runs[0].trajectory);
  // Tolerance 2e-3: YADE's Tsuji-type damping returns e to ~2e-5 at dt = 1e-5; the coarse step and
  // the first frame after the contact (no interpolation) add up to ~1e-3.
  EXPECT_NEAR(o.values.at("e_out"), 0.5, 2e-3);
  EXPECT_GT(runs[0].wall_seconds, 0.0);
}

// Measurement, not a test: every scenario through YADE with its observables printed.
// Run: ./demcheck_tests --gtest_also_run_disabled_tests --gtest_filter=Yade.DISABLED_MeasureAll
TEST(Yade, DISABLED_MeasureAll) {
  const char* only = std::getenv("DEMCHECK_YADE_ONLY");
  for (const auto& entry : fs::directory_iterator(DEMCHECK_SCENARIO_DIR)) {
    if (only != nullptr && entry.path().filename().string().find(only) == std::string::npos) continue;
    const Scenario s = load_scenario(entry.path().string());
    for (NormalModel model : {NormalModel::hooke, NormalModel::hertz, NormalModel::flores}) {
      std::vector<Case> group;
      for (const Case& c : s.cases)
        if (c.model == model) group.push_back(c);
      if (group.empty()) continue;
      const auto start = std::chrono::steady_clock::now();
      const fs::path dir = fs::temp_directory_path() / "demcheck-yade-measure" /
                           (entry.path().stem().string() + "-" + to_string(model));
      const std::vector<RunOutput> runs = yade::reference_code().run_group(group, {dir.string(), 600.0});
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << "== " << entry.path().filename().string() << " " << to_string(model) << " " << group.size()
                << " cases, " << wall << " s\n";
      double worst = 0.0;
      for (std::size_t k = 0; k < group.size(); ++k) {
        if (runs[k].status != "ok") {
          if (k == 0) std::cout << "  " << runs[k].status << ": " << runs[k].log << "\n";
          continue;
        }
        const Observables o = extract_observables(group[k], runs[k].trajectory);
        if (s.kind == TestKind{"normal_impact"}) {
          const double error = std::abs(o.values.at("e_out") - group[k].sweep_value);
          if (error > 1e-3) std::cout << "  " << group[k].label << ": e' = " << o.values.at("e_out") << "\n";
          worst = std::max(worst, error);
          continue;
        }
        if (s.kind == TestKind{"oblique_impact"} && std::fmod(group[k].sweep_value, 5.0) != 0.0) continue;
        std::cout << "  " << group[k].label << ":";
        for (const auto& [name, value] : o.values) std::cout << " " << name << "=" << value;
        std::cout << "\n";
      }
      if (s.kind == TestKind{"normal_impact"}) std::cout << "  max |e'-e| = " << worst << "\n";
    }
  }
}

}  // namespace
}  // namespace demcheck
