// The demcheck command as a user runs it: exit codes, what is written, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_helpers.h"
#include "support/scenarios.h"

namespace {

namespace fs = std::filesystem;

using Result = demcheck::test::CliResult;

Result demcheck(const std::string& args) { return demcheck::test::run_demcheck(args); }

fs::path fresh_dir(const std::string& name) { return demcheck::test::fresh_test_dir(name); }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A short valid scenario: the Hertz e = 0.5 head-on impact (its line numbers: support/scenarios.h).
constexpr std::string_view kImpact = demcheck::test::kSpheresHeadOn;
using demcheck::test::ScenarioText;

TEST(Cli, MisspelledKeyExitsTwoNamingFileLineAndKeyAndWritesNothing) {
  const fs::path dir = fresh_dir("misspelled");
  std::ofstream(dir / "bad.toml") << ScenarioText(kImpact)
                                          .replace("radius = 0.5\nmass = 1.0\nposition = [0, 0, 0.5025]",
                                                   "radus = 0.5\nmass = 1.0\nposition = [0, 0, 0.5025]")
                                          .str();
  const Result r = demcheck("run " + (dir / "bad.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // The line of `radus` in the file above: line 26.
  EXPECT_NE(r.output.find("bad.toml:26: bodies.right.radus: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, OutOfRangeRestitutionExitsTwo) {
  const fs::path dir = fresh_dir("range");
  std::ofstream(dir / "bad.toml") << ScenarioText(kImpact).set("materials.bead.restitution", "1.5").str();
  const Result r = demcheck("run " + (dir / "bad.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("materials.bead.restitution"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, RunWritesTrajectoriesObservablesAndTable) {
  const fs::path dir = fresh_dir("run");
  std::ofstream(dir / "impact.toml") << kImpact;
  const Result r = demcheck("run " + (dir / "impact.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"hertz_base/trajectory.csv", "hertz_base/contacts.csv", "hertz_base/observables.json",
                        "results.json", "results.md"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const std::string header = read(dir / "out" / "hertz_base/trajectory.csv").substr(0, 40);
  EXPECT_EQ(header.rfind("t,body,x,y,z,vx,vy,vz,wx,wy,wz", 0), 0u) << header;
}

TEST(Cli, SameScenarioGivesBitIdenticalOutputWhateverTheThreadCount) {
  const fs::path dir = fresh_dir("determinism");
  std::ofstream(dir / "impact.toml") << kImpact;
  ASSERT_EQ(demcheck("--threads 1 run " + (dir / "impact.toml").string() + " --out " + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(demcheck("--threads 2 run " + (dir / "impact.toml").string() + " --out " + (dir / "b").string()).exit_code, 0);
  for (const char* f : {"hertz_base/trajectory.csv", "hertz_base/contacts.csv", "results.json"})
    EXPECT_EQ(read(dir / "a" / f), read(dir / "b" / f)) << f;
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* command : {"--help", "run --help", "verify --help"}) {
    const Result r = demcheck(command);
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << command << ": " << r.output;
  }
}

}  // namespace

namespace {

TEST(Cli, TimeStepAboveAFifteenthOfTheContactTimeIsAWarning) {
  // Hertz, M = 0.5, R = 0.25, v_c = 1: t_c = 2.868 (0.25 / (0.25 * 274725^2 * 1))^(1/5) = 19.2 ms,
  // so t_c / 15 = 1.28 ms; dt = 2 ms must be flagged (physics.md sec. 6.3), and the run still completes.
  const fs::path dir = fresh_dir("dt_warning");
  std::ofstream(dir / "coarse.toml") << ScenarioText(kImpact).set("run.dt", "2e-3").str();
  const Result r = demcheck("run " + (dir / "coarse.toml").string() + " --out " + (dir / "out").string());
  EXPECT_NE(r.output.find("warning:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t_c/15"), std::string::npos) << r.output;
  EXPECT_NE(read(dir / "out" / "results.md").find("## Warnings"), std::string::npos);
}

// Where two variants of a code would run the same input (LAMMPS's naive mapping of Hooke is the
// workaround's deck line for line), it runs once and both columns carry its output, saying so.
// verify --invariance adds the rows of the four transformations (harness/run/invariance.h); plain
// verify has none. The gap is off the step grid (invariance_test.cpp), so every row passes.
TEST(Cli, VerifyWithInvarianceAddsItsRowsAndPlainVerifyHasNone) {
  const fs::path dir = fresh_dir("invariance");
  fs::create_directories(dir / "scenarios");
  std::ofstream(dir / "scenarios" / "impact.toml") << ScenarioText(kImpact)
                                                         .set("bodies.left.position", "[0, 0, -0.502513]")
                                                         .set("bodies.right.position", "[0, 0, 0.502513]")
                                                         .str();
  const std::string args = "verify --solver-only --scenarios " + (dir / "scenarios").string() + " --out ";
  auto references = [](const fs::path& results) {
    std::vector<std::string> found;
    for (const nlohmann::json& row : nlohmann::json::parse(read(results))) {
      const std::string reference = row.at("reference");
      if (reference.rfind("invariance/", 0) != 0) continue;
      EXPECT_EQ(row.at("status"), "pass") << row.dump();
      if (std::find(found.begin(), found.end(), reference) == found.end()) found.push_back(reference);
    }
    std::sort(found.begin(), found.end());
    return found;
  };
  Result r = demcheck(args + (dir / "plain").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(references(dir / "plain" / "results.json").empty());
  r = demcheck(args + (dir / "with").string() + " --invariance");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(references(dir / "with" / "results.json"),
            (std::vector<std::string>{"invariance/boost", "invariance/permutation", "invariance/rotation",
                                      "invariance/swap"}));
}

TEST(Cli, IdenticalInputsOfTwoVariantsRunOnce) {
  const fs::path dir = fresh_dir("identical_inputs");
  fs::create_directories(dir / "scenarios");
  std::ofstream(dir / "scenarios" / "impact.toml")
      << ScenarioText(kImpact).set("run.models", "[\"hooke\", \"hertz\"]").str();
  const fs::path counter = dir / "runs.txt";
  const fs::path fake = dir / "fake-lmp";
  std::ofstream(fake) << "#!/bin/sh\necho \"$PWD\" >> " << counter.string() << "\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  ::setenv("DEMCHECK_LMP", fake.c_str(), 1);
  const Result r = demcheck("verify --scenarios " + (dir / "scenarios").string() + " --codes lammps --out " +
                            (dir / "out").string());
  ::unsetenv("DEMCHECK_LMP");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // failed rows
  std::istringstream runs(read(counter));
  std::string line;
  std::vector<std::string> folders;
  while (std::getline(runs, line))
    if (line.find("/out/work/") != std::string::npos) folders.push_back(line);  // not `lmp -h`
  // hooke once (workaround), hertz twice (the naive deck differs: tsuji with e itself)
  ASSERT_EQ(folders.size(), 3u) << read(counter);
  EXPECT_EQ(std::count_if(folders.begin(), folders.end(),
                          [](const std::string& f) { return f.find("lammps-naive") != std::string::npos; }),
            1);
  const std::string results = read(dir / "out" / "results.json");
  EXPECT_NE(results.find("lammps ran this input, identical line for line"), std::string::npos);
}

}  // namespace

namespace {

// A scenario handed to LAMMPS under MPI: the same deck, run by `mpirun -np 2 lmp`.
TEST(Cli, RunThroughLammpsUnderMpi) {
  if (std::system("command -v lmp > /dev/null 2>&1 && command -v mpirun > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "lmp or mpirun not installed";
  const fs::path dir = fresh_dir("mpi");
  std::ofstream(dir / "impact.toml") << kImpact;
  const Result r = demcheck("run " + (dir / "impact.toml").string() + " --out " + (dir / "out").string() +
                            " --code lammps --mpi 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read(dir / "out" / "work" / "hertz" / "log.lammps").find("on 2 procs"), std::string::npos);
  EXPECT_NE(read(dir / "out" / "results.json").find("\"code\": \"lammps\""), std::string::npos);
  const Result bad = demcheck("run " + (dir / "impact.toml").string() + " --out " + (dir / "bad").string() +
                              " --mpi 2");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--mpi 2 needs --code lammps"), std::string::npos) << bad.output;
}

}  // namespace

namespace {

// `demcheck bench` end to end on a small deck: the JSON carries the documented keys for every code
// and thread count, the solver's threads agree to the bit, and both codes pass the physics check.
TEST(Cli, BenchWritesTheFiguresAndChecksThePhysics) {
  const fs::path dir = fresh_dir("bench");
  const bool have_lammps = std::system("command -v lmp > /dev/null 2>&1 && command -v mpirun > /dev/null 2>&1") == 0;
  const Result r = demcheck("bench --particles 512 --steps 200 --thermo 50 --repeat 1 --json " +
                            (dir / "bench.json").string() + " --work " + (dir / "work").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bit-identical to those of 1 thread"), std::string::npos) << r.output;
  const nlohmann::json figures = nlohmann::json::parse(read(dir / "bench.json"));
  // solver 1 and 2 threads, LAMMPS 1 and 2 ranks, and two 1-thread solver runs at once
  ASSERT_EQ(figures.size(), 5u);
  EXPECT_EQ(figures[4]["code"], "solver_two_runs_at_once");
  EXPECT_EQ(figures[4]["threads"], 2);
  EXPECT_NE(r.output.find("machine: two independent 1-thread solver runs at once reach"), std::string::npos);
  EXPECT_NE(r.output.find("solver speed-up 1 -> 2 cores as a share of that ceiling: "), std::string::npos);
  for (const auto& f : figures) {
    for (const char* key : {"code", "threads", "particles", "steps", "contacts_per_particle", "particle_steps_per_s"})
      EXPECT_TRUE(f.contains(key)) << key;
    EXPECT_EQ(f["particles"], 512);
    if (f["code"] != "lammps" || have_lammps) {
      EXPECT_EQ(f["status"], "ok") << f.dump();
      EXPECT_GT(f["particle_steps_per_s"].get<double>(), 0.0);
      EXPECT_NEAR(f["contacts"][0].get<double>(), 5.25, 1e-12);  // 8 x 8 x 8 lattice: 3 x 7 x 64 x 2 / 512
    }
  }
  if (have_lammps) {
    EXPECT_NE(r.output.find("same physics?"), std::string::npos);
  }
}

}  // namespace
