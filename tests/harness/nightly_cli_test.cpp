// `demcheck nightly`, `history`, `diff` and `report` as a user runs them, on a one-scenario folder
// with the solver only (seconds, not the full matrix).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;

using Result = demcheck::test::CliResult;

Result demcheck(const std::string& args) { return demcheck::test::run_demcheck(args); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = demcheck::test::fresh_test_dir("nightly_" + name);
  fs::create_directories(dir / "scenarios");
  return dir;
}

// A Hooke sphere on a plate, e = 0.5, asserted to 1e-3 against the closed form e' = e.
std::string impact(double dt) {
  return "[test]\nname = \"normal_impact\"\n\n[run]\nmodels = [\"hooke\"]\ndt = " + std::to_string(dt) +
         "\nduration = 0.05\nrecord_every = 1\n\n[materials.bead]\nyoung = 0.5e6\npoisson = 0.3\nrestitution = 0.5\n\n"
         "[bodies.ball]\nshape = \"sphere\"\nmaterial = \"bead\"\nradius = 0.5\nmass = 1.0\nposition = [0, 0, 0.505]\n"
         "velocity = [0, 0, -1]\n\n[bodies.floor]\nshape = \"plate\"\nmaterial = \"bead\"\nposition = [0, 0, 0]\n"
         "normal = [0, 0, 1]\n\n[tolerances.e_out]\nkind = \"abs\"\nvalue = 1e-3\nwhy = \"test\"\n";
}

std::string nightly(const fs::path& dir) {
  return "nightly --solver-only --db " + (dir / "history.db").string() + " --scenarios " +
         (dir / "scenarios").string() + " --out " + (dir / "report").string();
}

TEST(NightlyCli, TwoRunsThenAPlantedRegressionIsFlaggedByDiff) {
  const fs::path dir = fresh_dir("regression");
  std::ofstream(dir / "scenarios" / "impact.toml") << impact(1e-5);
  Result r = demcheck(nightly(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stored as run 1"), std::string::npos) << r.output;
  r = demcheck(nightly(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"index.html", "results.json", "results.md", "junit.xml", "run.json", "data/index.json"})
    EXPECT_TRUE(fs::exists(dir / "report" / f)) << f;

  r = demcheck("history --db " + (dir / "history.db").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("nightly"), std::string::npos) << r.output;
  r = demcheck("diff 1 2 --db " + (dir / "history.db").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;  // the same build and scenario: bit-identical rows

  // A time step 100 times larger breaks e' = e by more than 1e-3: new failures, exit 1.
  std::ofstream(dir / "scenarios" / "impact.toml") << impact(1e-3);
  r = demcheck(nightly(dir));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("stored as run 3"), std::string::npos) << r.output;
  r = demcheck("diff 2 3 --db " + (dir / "history.db").string() + " --html " + (dir / "diff.html").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("e_out"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "diff.html"));

  r = demcheck("report --run 3 --only-failing --db " + (dir / "history.db").string() + " --out " +
               (dir / "rerendered").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "rerendered" / "index.html"));
  std::ifstream in(dir / "rerendered" / "results.json");
  std::stringstream json;
  json << in.rdbuf();
  EXPECT_NE(json.str().find("\"fail\""), std::string::npos);
  EXPECT_EQ(json.str().find("\"pass\""), std::string::npos);  // --only-failing
  fs::remove_all(dir);
}

// The scenarios of the folder's nightly/ subfolder (the reduced-gravity matrix) run in nightly only.
TEST(NightlyCli, TheNightlyFolderRunsInNightlyNotInVerify) {
  const fs::path dir = fresh_dir("folder");
  fs::create_directories(dir / "scenarios" / "nightly");
  std::ofstream(dir / "scenarios" / "impact.toml") << impact(1e-5);
  std::string slow = impact(1e-5);
  slow.replace(slow.find("name = \"normal_impact\""), 22, "name = \"slow_impact\"\nkind = \"normal_impact\"");
  std::ofstream(dir / "scenarios" / "nightly" / "slow.toml") << slow;
  auto tests_in = [&](const fs::path& report) {
    std::ifstream in(report / "results.json");
    std::stringstream json;
    json << in.rdbuf();
    return std::pair{json.str().find("\"normal_impact\"") != std::string::npos,
                     json.str().find("\"slow_impact\"") != std::string::npos};
  };
  Result r = demcheck(nightly(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(tests_in(dir / "report"), std::pair(true, true));
  r = demcheck("verify --solver-only --scenarios " + (dir / "scenarios").string() + " --out " +
               (dir / "verify").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(tests_in(dir / "verify"), std::pair(true, false));
  fs::remove_all(dir);
}

TEST(NightlyCli, CorruptDatabaseExitsTwoBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("corrupt");
  std::ofstream(dir / "scenarios" / "impact.toml") << impact(1e-5);
  std::ofstream(dir / "history.db") << "this is not an SQLite file, just some bytes that are long enough......";
  const Result r = demcheck(nightly(dir));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("history.db"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "report"));  // nothing ran, nothing written
  fs::remove_all(dir);
}

TEST(NightlyCli, MissingRunIdExitsTwoNamingTheRuns) {
  const fs::path dir = fresh_dir("missing");
  std::ofstream(dir / "scenarios" / "impact.toml") << impact(1e-5);
  ASSERT_EQ(demcheck(nightly(dir)).exit_code, 0);
  Result r = demcheck("diff 1 9 --db " + (dir / "history.db").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no run with id 9"), std::string::npos) << r.output;
  r = demcheck("report --run 9 --db " + (dir / "history.db").string() + " --out " + (dir / "x").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x"));
  fs::remove_all(dir);
}

}  // namespace
