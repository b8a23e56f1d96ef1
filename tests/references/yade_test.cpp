// references/yade: the generated script (golden file), the output parser (captured output) and the
// runner's failure modes (missing binary, crashing binary). The real YADE: yade_run_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/observe/observables.h"
#include "harness/scenario/scenario.h"
#include "demcheck/core/subprocess.h"
#include "demcheck/yade/yade.h"
#include "support/paths.h"
#include "yade_helpers.h"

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
  const fs::path path = fs::path(test::test_data_dir()) / "yade" / name;
  if (regenerate()) {
    fs::create_directories(path.parent_path());
    write_file(path, actual);
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " is missing: run with DEMCHECK_REGENERATE_GOLDEN=1";
  EXPECT_TRUE(read_file(path) == actual) << path << " differs from the generated text";
}

using test::ScopedEnvironment;
using test::small_impact_group;
using test::yade_scratch;

TEST(Yade, ScriptMatchesGoldenFile) {
  const std::vector<Case> group = small_impact_group(1e-4);
  ASSERT_EQ(group.size(), 2u);
  expect_golden("normal_impact_hertz_script.py", yade::make_script(group));
}

TEST(Yade, MapsOnlyWhatYadeHas) {
  const Scenario sliding = test::load_bundled("5_sliding.toml");
  for (const Case& c : sliding.cases) EXPECT_FALSE(yade::map_case(c).available) << c.label;
  const Scenario spinning = test::load_bundled("7_spinning.toml");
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
  const fs::path captured = fs::path(test::test_data_dir()) / "yade" / "normal_impact_hertz_trajectories.bin";
  if (regenerate() && !find_in_path("yade").empty()) {
    const fs::path dir = yade_scratch("capture");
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
  ScopedEnvironment env("DEMCHECK_YADE", "not-a-binary");
  const std::vector<RunOutput> runs =
      yade::reference_code().run_group(small_impact_group(1e-4), {yade_scratch("missing").string(), 10.0});
  for (const RunOutput& r : runs) {
    EXPECT_EQ(r.status, "unavailable");
    EXPECT_NE(r.log.find("not-a-binary not found"), std::string::npos) << r.log;
  }
}

TEST(Yade, CrashingBinaryFailsWithLogPath) {
  const fs::path dir = yade_scratch("crash");
  fs::create_directories(dir);
  const fs::path fake = dir / "fake-yade";
  write_file(fake, "#!/bin/sh\necho 'fake yade: giving up' >&2\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  ScopedEnvironment env("DEMCHECK_YADE", fake.string());
  const std::vector<RunOutput> runs =
      yade::reference_code().run_group(small_impact_group(1e-4), {(dir / "group").string(), 10.0});
  for (const RunOutput& r : runs) {
    EXPECT_EQ(r.status, "failed");
    EXPECT_NE(r.log.find((dir / "group" / "yade.log").string()), std::string::npos) << r.log;
    EXPECT_NE(r.log.find((dir / "group" / "script.py").string()), std::string::npos) << r.log;
  }
}

}  // namespace
}  // namespace demcheck
