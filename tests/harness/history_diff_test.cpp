// The diff of two runs: planted regressions, fixes and info changes in runs stored in and read back
// from the history database; the tolerance rules; the text renderings.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "harness/history/history.h"
#include "support/rows.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

using test::make_row;

// Stores both runs in a fresh database and diffs what comes back, as `demcheck diff` will.
RunDiff diff_stored(const std::vector<Row>& a, const std::vector<Row>& b) {
  const std::string path = (fs::temp_directory_path() /
                            ("demcheck_history_diff_" + std::to_string(getpid()) + ".sqlite"))
                               .string();
  RunDiff d;
  {
    HistoryDb db(path);
    RunInfo info;
    info.kind = "nightly";
    long id_a = db.store_run(info, a, {});
    long id_b = db.store_run(info, b, {});
    d = diff_runs(db.rows(id_a), db.rows(id_b));
  }
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
  return d;
}

// The planted run pair: A, and B with one change of each kind.
struct Planted {
  std::vector<Row> a, b;
};

Planted planted() {
  Planted p;
  p.a = {make_row("rolling", "v0=1", "distance", 2.5484).code("lammps").tol(1e-3).status("pass"),    // moves beyond tol
         make_row("sliding", "v0=5", "distance", 1.0).code("lammps").tol(1e-3).status("pass"),       // newly fails
         make_row("stack", "n=3", "height", 1.5).code("lammps").tol(1e-3).status("fail"),            // gets fixed
         make_row("spinning", "w0=10", "angle", 1.0).code("lammps").tol(1e-3).status("pass"),        // vanishes
         make_row("normal_impact", "e=0.50", "e_out", 0.5).code("lammps").tol(1e-3).status("pass"),  // the same
         make_row("normal_impact", "e=0.50", "t_contact", 3e-4).code("lammps").tol(nan).status("info"),
         make_row("cohesion", "g=1", "pull_off", 1.0).code("lammps").tol(1e-3).status("pass")};  // moves within tol
  p.b = p.a;
  p.b[0].value = 2.5516;
  p.b[1].value = 1.5;
  p.b[1].status = "fail";
  p.b[1].note = "off by 0.5";
  p.b[2].value = 1.0;
  p.b[2].status = "pass";
  p.b[6].value = 1.0005;
  p.b.erase(p.b.begin() + 3);
  p.b.push_back(make_row("twisting", "w0=1", "torque", 1.0).code("lammps").tol(1e-3).status("pass"));  // appears
  return p;
}

TEST(HistoryDiff, FindsEachPlantedChangeInTwoStoredRuns) {
  const Planted p = planted();
  const RunDiff d = diff_stored(p.a, p.b);
  ASSERT_EQ(d.moved.size(), 1u);
  EXPECT_EQ(d.moved[0].after.test, "rolling");
  EXPECT_EQ(d.moved[0].before.value, 2.5484);
  EXPECT_EQ(d.moved[0].after.value, 2.5516);
  EXPECT_EQ(d.moved[0].why, "moved by 0.0032 > tol 0.001 (abs)");
  ASSERT_EQ(d.new_failures.size(), 1u);
  EXPECT_EQ(d.new_failures[0].after.test, "sliding");
  EXPECT_EQ(d.new_failures[0].why, "status pass -> fail: off by 0.5");
  ASSERT_EQ(d.fixed.size(), 1u);
  EXPECT_EQ(d.fixed[0].after.test, "stack");
  ASSERT_EQ(d.vanished.size(), 1u);
  EXPECT_EQ(d.vanished[0].test, "spinning");
  ASSERT_EQ(d.appeared.size(), 1u);
  EXPECT_EQ(d.appeared[0].test, "twisting");
  EXPECT_TRUE(d.lost.empty());
  EXPECT_TRUE(d.gained.empty());
  EXPECT_EQ(d.unchanged, 3);  // e_out, the info row, pull_off within its tolerance
  EXPECT_EQ(d.moved_info, 0);
  EXPECT_TRUE(d.regression());

  const std::string text = diff_text(d, 3, 5);
  EXPECT_EQ(text.rfind("run 3 -> run 5: REGRESSION\n", 0), 0u) << text;
  EXPECT_NE(text.find("  rolling v0=1 hertz lammps distance analytic: 2.5484 -> 2.5516 (moved by "
                      "0.0032 > tol 0.001 (abs))\n"),
            std::string::npos)
      << text;
  size_t last = 0;  // sections in the order of RunDiff
  for (const char* section : {"\nmoved (1):", "\nnew failures (1):", "\nfixed (1):",
                              "\nappeared (1):", "\nvanished (1):"}) {
    const size_t at = text.find(section);
    ASSERT_NE(at, std::string::npos) << section << " missing in\n" << text;
    EXPECT_GT(at, last) << section << " out of order in\n" << text;
    last = at;
  }
  EXPECT_EQ(text.find("\nlost"), std::string::npos) << "empty sections are left out";

  const std::string md = diff_markdown(d, 3, 5);
  EXPECT_NE(md.find("### moved (1)\n\n| test | case | model | code | metric | reference | run 3 | "
                    "run 5 | why |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| rolling | v0=1 | hertz | lammps | distance | analytic | 2.5484 | 2.5516 | "
                    "moved by 0.0032 > tol 0.001 (abs) |\n"),
            std::string::npos)
      << md;
}

TEST(HistoryDiff, AChangedInfoRowIsNotARegression) {
  const Planted p = planted();
  std::vector<Row> b = p.a;
  b[5].value = 3.1e-4;  // the info row only
  const RunDiff d = diff_stored(p.a, b);
  EXPECT_EQ(d.moved_info, 1);
  EXPECT_EQ(d.unchanged, static_cast<long>(p.a.size()) - 1);
  EXPECT_TRUE(d.moved.empty() && d.new_failures.empty() && d.fixed.empty() && d.lost.empty() &&
              d.appeared.empty() && d.vanished.empty());
  EXPECT_FALSE(d.regression());
  EXPECT_EQ(diff_text(d, 1, 2).rfind("run 1 -> run 2: no regression\n", 0), 0u);
}

TEST(HistoryDiff, RelativeToleranceScalesWithExpectedThenValueA) {
  Row a = make_row("t", "c", "m", 10.0).code("lammps").tol(1e-2).status("pass");
  a.tol_kind = "rel";
  Row b = a;
  b.value = 10.05;  // |change| 0.05 <= 0.01 * |10|
  EXPECT_EQ(diff_runs({a}, {b}).unchanged, 1);
  b.value = 10.2;  // 0.2 > 0.1
  RunDiff d = diff_runs({a}, {b});
  ASSERT_EQ(d.moved.size(), 1u);
  EXPECT_NE(d.moved[0].why.find("(rel)"), std::string::npos) << d.moved[0].why;

  a.value = 2.0;  // expected 0 in B: relative to A's value, 0.01 * 2 = 0.02
  b.expected = 0.0;
  b.value = 2.01;
  EXPECT_EQ(diff_runs({a}, {b}).unchanged, 1);
  b.value = 2.03;
  EXPECT_EQ(diff_runs({a}, {b}).moved.size(), 1u);
}

TEST(HistoryDiff, ToleranceOfBThenOfA) {
  Row a = make_row("t", "c", "m", 1.0).code("lammps").tol(1e-3).status("pass");
  Row b = a;
  b.value = 1.05;
  b.tol = 0.1;  // B loosened the tolerance: B's applies
  EXPECT_EQ(diff_runs({a}, {b}).unchanged, 1);
  a.tol = 0.1;
  b.tol = nan;  // B no longer asserts: A's applies
  b.tol_kind = "";
  EXPECT_EQ(diff_runs({a}, {b}).unchanged, 1);
  b.value = 1.2;
  EXPECT_EQ(diff_runs({a}, {b}).moved.size(), 1u);
}

TEST(HistoryDiff, NaNOnOneSideMovesAndOnBothDoesNot) {
  Row a = make_row("t", "c", "m", 1.0).code("lammps").tol(1e-3).status("expected_divergence");
  Row b = a;
  b.value = nan;
  RunDiff d = diff_runs({a}, {b});
  ASSERT_EQ(d.moved.size(), 1u);
  EXPECT_EQ(d.moved[0].why, "value became n/a");
  a.value = nan;
  EXPECT_EQ(diff_runs({a}, {b}).unchanged, 1);
}

TEST(HistoryDiff, RepeatedKeysMatchInOrder) {
  const Row first = make_row("t", "c", "m", 1.0).code("lammps").tol(1e-3).status("pass");
  Row second = first;
  second.value = 2.0;
  Row third = first;
  third.value = 3.0;
  EXPECT_EQ(diff_runs({first, second}, {first, second}).unchanged, 2);
  RunDiff d = diff_runs({first, second}, {first, second, third});
  EXPECT_EQ(d.unchanged, 2);
  ASSERT_EQ(d.appeared.size(), 1u);
  EXPECT_EQ(d.appeared[0].value, 3.0);
  d = diff_runs({first, second, third}, {first, second});
  ASSERT_EQ(d.vanished.size(), 1u);
  EXPECT_EQ(d.vanished[0].value, 3.0);
}

TEST(HistoryDiff, LostGainedVanishedAndNewFailingRows) {
  const Row pass = make_row("t", "c", "m", 1.0).code("lammps").tol(1e-3).status("pass");
  Row unavailable = pass;
  unavailable.value = nan;
  unavailable.status = "unavailable";
  unavailable.note = "yade is not installed";
  RunDiff d = diff_runs({pass}, {unavailable});
  ASSERT_EQ(d.lost.size(), 1u);
  EXPECT_EQ(d.lost[0].why, "status pass -> unavailable: yade is not installed");
  EXPECT_TRUE(d.regression());

  d = diff_runs({unavailable}, {pass});  // a code became available: news, not a regression
  EXPECT_EQ(d.gained.size(), 1u);
  EXPECT_FALSE(d.regression());

  const Row info = make_row("t", "c", "other", 1.0).code("lammps").tol(nan).status("info");
  EXPECT_FALSE(diff_runs({info}, {}).regression());  // a vanished info row
  EXPECT_TRUE(diff_runs({pass}, {}).regression());   // a vanished passing row

  Row failing = pass;
  failing.status = "fail";
  d = diff_runs({}, {failing});  // a new row that fails is a new failure, not just "appeared"
  ASSERT_EQ(d.new_failures.size(), 1u);
  EXPECT_FALSE(d.new_failures[0].has_before);
  EXPECT_TRUE(d.appeared.empty());
  EXPECT_TRUE(d.regression());
  EXPECT_NE(diff_text(d, 1, 2).find("m analytic: (absent) -> 1 (new row, status fail)"),
            std::string::npos)
      << diff_text(d, 1, 2);
}

TEST(HistoryText, OneLinePerRunWithShortCommitAndCounts) {
  RunSummary first;
  first.id = 1;
  first.info.kind = "nightly";
  first.info.started_at = "2026-12-13T19:15:19Z";
  first.info.commit = "ae825f2b9c31d4e5f60718293a4b5c6d7e8f9012";
  first.info.host = "ci-1";
  first.info.wall_seconds = 143.0;
  first.counts_by_status = {{"info", 3}, {"pass", 2}, {"fail", 1}, {"zzz", 4}};
  RunSummary second = first;
  second.id = 2;
  second.counts_by_status.clear();
  const std::string text = history_text({first, second});
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;  // a header and two runs
  EXPECT_NE(
      text.find("    1  2026-12-13T19:15:19Z  ae825f2b9c31  ci-1  nightly      143.0  pass 2, "
                "fail 1, info 3, zzz 4\n"),
      std::string::npos)
      << text;
  EXPECT_EQ(text.find("ae825f2b9c31d"), std::string::npos) << text;
  EXPECT_NE(text.find("no rows"), std::string::npos) << text;
  EXPECT_EQ(history_text({}), "no runs stored\n");
}

}  // namespace
}  // namespace demcheck
