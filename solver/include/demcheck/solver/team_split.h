// How a team loop's items are split among the threads of a parallel region, measured instead of
// equal: each thread times its share, and after the loop's barrier one thread moves the cuts so that
// every share takes the same time. Equal shares leave a thread waiting at every barrier when the
// cores run at different speeds (measured on this project's 2-core virtual machines: one core 20-30%
// slower than the other for minutes at a time, either one) or when some items cost more (the
// plates' sums). Which thread computes an item changes no bit: every item of a team loop writes
// only its own output (parallel.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace demcheck::solver {

class TeamSplit {
 public:
  static constexpr int kMaxTeam = 64;

  struct Share {
    long begin = 0, end = 0;
  };

  // Thread `thread`'s items of 0 .. count in a team of `team`: consecutive ranges in thread order,
  // together every item once (the cuts are fractions, rounded the same way for both neighbours).
  // Equal shares for a team the cuts are not for (update() sets them up for it).
  Share share(long count, int thread, int team) const {
    const bool measured = team == team_;
    const auto at = [&](int t) -> long {
      if (t == 0) return 0;
      if (t == team) return count;
      if (!measured) return count * t / team;
      return std::llround(cut_[t] * static_cast<double>(count));
    };
    return {at(thread), at(thread + 1)};
  }

  // What thread `thread` took for its share (before the loop's barrier).
  void record(int thread, long items, double seconds) {
    if (thread >= kMaxTeam) return;
    items_[thread] = items;
    seconds_[thread] = seconds;
  }

  // One thread, after the loop's barrier and before any thread's next share: each thread's fraction
  // moves a quarter of the way to its rate's part of the team's rate (items per second), so the
  // times converge to equal (that is the fixed point) without following one step's noise. A thread
  // keeps at least a quarter of an equal share, so that it is still measured.
  void update(int team) {
    if (team != team_) {
      reset(team);
      return;
    }
    if (team_ < 2) return;
    double total = 0.0;
    std::array<double, kMaxTeam> rate{};
    for (int t = 0; t < team_; ++t) {
      if (items_[t] <= 0 || !(seconds_[t] > 0.0)) return;  // nothing measured: keep the cuts
      rate[t] = static_cast<double>(items_[t]) / seconds_[t];
      total += rate[t];
    }
    // the new fractions sum to 1 (the old ones do, and so do the rates' parts); those below the
    // floor are raised to it, and the others scaled to make room, until none is below it
    std::array<double, kMaxTeam> fraction{};
    std::array<bool, kMaxTeam> floored{};
    for (int t = 0; t < team_; ++t) {
      const double now = cut_[t + 1] - cut_[t];
      fraction[t] = now + kGain * (rate[t] / total - now);
    }
    const double floor = 0.25 / team_;
    for (bool again = true; again;) {
      again = false;
      double free_sum = 0.0, room = 1.0;
      for (int t = 0; t < team_; ++t) {
        if (!floored[t] && fraction[t] < floor) floored[t] = again = true;
        if (floored[t]) room -= floor;
        else free_sum += fraction[t];
      }
      for (int t = 0; t < team_; ++t) fraction[t] = floored[t] ? floor : fraction[t] * room / free_sum;
    }
    double cut = 0.0;
    for (int t = 0; t < team_; ++t) {
      cut_[t] = cut;
      cut += fraction[t];
    }
    cut_[team_] = 1.0;
  }

  double fraction(int thread) const { return cut_[thread + 1] - cut_[thread]; }

 private:
  static constexpr double kGain = 0.25;

  void reset(int team) {
    team_ = team <= kMaxTeam ? team : 0;  // (a larger team keeps equal shares)
    for (int t = 0; t <= team_; ++t) cut_[t] = team_ > 0 ? static_cast<double>(t) / team_ : 0.0;
    items_.fill(0);
    seconds_.fill(0.0);
  }

  int team_ = 0;
  std::array<double, kMaxTeam + 1> cut_{};
  std::array<long, kMaxTeam> items_{};
  std::array<double, kMaxTeam> seconds_{};
};

}  // namespace demcheck::solver
