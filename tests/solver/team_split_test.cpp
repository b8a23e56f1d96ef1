// TeamSplit (team_split.h): the shares cover every item once, and the measured cuts move to where
// every thread's share takes the same time. The loops' bits not depending on the split is
// ParticleSystem's 1-thread against 2-thread test (particles_test.cpp).
#include <gtest/gtest.h>

#include <vector>

#include "demcheck/solver/team_split.h"

namespace demcheck::solver {
namespace {

// Every item once, in thread order, for counts the cuts do not divide.
void expect_cover(const TeamSplit& split, long count, int team) {
  long next = 0;
  for (int t = 0; t < team; ++t) {
    const TeamSplit::Share s = split.share(count, t, team);
    EXPECT_EQ(s.begin, next) << "thread " << t << " of " << team << ", " << count << " items";
    EXPECT_LE(s.begin, s.end);
    next = s.end;
  }
  EXPECT_EQ(next, count);
}

// A team whose thread t runs `speed[t]` items a second: each update sees the seconds of its shares.
void run_rounds(TeamSplit& split, long count, const std::vector<double>& speed, int rounds) {
  const int team = static_cast<int>(speed.size());
  for (int r = 0; r < rounds; ++r) {
    for (int t = 0; t < team; ++t) {
      const TeamSplit::Share s = split.share(count, t, team);
      split.record(t, s.end - s.begin, static_cast<double>(s.end - s.begin) / speed[t]);
    }
    split.update(team);
  }
}

TEST(TeamSplit, EqualSharesUntilMeasured) {
  TeamSplit split;
  const TeamSplit::Share first = split.share(10, 0, 2), second = split.share(10, 1, 2);
  EXPECT_EQ(first.begin, 0);
  EXPECT_EQ(first.end, 5);
  EXPECT_EQ(second.begin, 5);
  EXPECT_EQ(second.end, 10);
  expect_cover(split, 7, 3);
}

// Thread 1 at 3/4 of thread 0's speed: equal times need 4/7 and 3/7 of the items. Hand-computed:
// the first update sets up the team, then each moves a quarter of the way, so after 40 updates the
// share is within 0.75^39 (~1e-5) of 4/7.
TEST(TeamSplit, MovesTheCutUntilTheTimesAreEqual) {
  TeamSplit split;
  const std::vector<double> speed = {4.0e6, 3.0e6};
  run_rounds(split, 100000, speed, 40);
  EXPECT_NEAR(split.fraction(0), 4.0 / 7.0, 1e-4);
  EXPECT_NEAR(split.fraction(1), 3.0 / 7.0, 1e-4);
  const TeamSplit::Share a = split.share(100000, 0, 2), b = split.share(100000, 1, 2);
  EXPECT_NEAR(static_cast<double>(a.end - a.begin) / speed[0], static_cast<double>(b.end - b.begin) / speed[1],
              1e-4 * 100000 / speed[1]);
  expect_cover(split, 100000, 2);
  expect_cover(split, 13, 2);  // other counts (a rebuild changes the slot count) by the same cuts
}

TEST(TeamSplit, ThreeThreadsAndAFloor) {
  TeamSplit split;
  run_rounds(split, 1000, {1.0, 1.0, 1.0e-6}, 100);  // a thread a million times slower
  EXPECT_GE(split.fraction(2), 0.25 / 3 - 1e-12);     // still measured: a quarter of an equal share
  EXPECT_NEAR(split.fraction(0), split.fraction(1), 1e-12);
  expect_cover(split, 1000, 3);
}

// A team of another size (a region sized for fewer items) starts again from equal shares.
TEST(TeamSplit, AnotherTeamStartsFromEqualShares) {
  TeamSplit split;
  run_rounds(split, 1000, {4.0, 1.0}, 20);
  EXPECT_GT(split.fraction(0), 0.7);
  const TeamSplit::Share s = split.share(900, 1, 3);  // not yet set up for 3: equal
  EXPECT_EQ(s.begin, 300);
  EXPECT_EQ(s.end, 600);
  split.update(3);
  EXPECT_DOUBLE_EQ(split.fraction(0), 1.0 / 3.0);
  expect_cover(split, 900, 3);
}

// Nothing measured (a share of no items, or no time) keeps the cuts.
TEST(TeamSplit, KeepsTheCutsWithoutAMeasurement) {
  TeamSplit split;
  split.update(2);
  split.record(0, 5, 1.0);
  split.record(1, 0, 0.0);
  split.update(2);
  EXPECT_DOUBLE_EQ(split.fraction(0), 0.5);
}

}  // namespace
}  // namespace demcheck::solver
