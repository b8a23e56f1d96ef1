// The codes' trajectories against each other, and the pairwise summary of their observables.
#include "harness/compare/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "harness/kinds/kinds.h"
#include "harness/observe/observables_util.h"

namespace demcheck {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string code_label(const CodeResults& c) { return demcheck::code_label(c.code, c.variant); }

// The moving body's state of trajectory `t` at time `time`, interpolated linearly between frames.
bool sample_at(const Trajectory& t, int body, double time, BodySample& out) {
  const auto& f = t.frames;
  if (f.empty() || time < f.front().time || time > f.back().time) return false;
  auto upper = std::lower_bound(f.begin(), f.end(), time, [](const Frame& a, double x) { return a.time < x; });
  if (upper == f.begin()) {
    out = upper->bodies[body];
    return true;
  }
  const Frame& b = *upper;
  const Frame& a = *(upper - 1);
  const double w = b.time > a.time ? (time - a.time) / (b.time - a.time) : 0.0;
  const BodySample& sa = a.bodies[body];
  const BodySample& sb = b.bodies[body];
  out.position = (1 - w) * sa.position + w * sb.position;
  out.velocity = (1 - w) * sa.velocity + w * sb.velocity;
  out.angular_velocity = (1 - w) * sa.angular_velocity + w * sb.angular_velocity;
  return true;
}

struct Difference {
  double max = 0.0, sum_squares = 0.0;
  long count = 0;
  void add(double d) {
    max = std::max(max, d);
    sum_squares += d * d;
    ++count;
  }
  double rms() const { return count > 0 ? std::sqrt(sum_squares / static_cast<double>(count)) : kNaN; }
};

}  // namespace

std::vector<Row> trajectory_divergence(const Scenario& s, const std::vector<CodeResults>& codes) {
  std::vector<Row> rows;
  for (std::size_t a = 0; a < codes.size(); ++a) {
    for (std::size_t b = a + 1; b < codes.size(); ++b) {
      for (std::size_t k = 0; k < s.cases.size(); ++k) {
        const CaseResult& ra = codes[a].results[k];
        const CaseResult& rb = codes[b].results[k];
        const Case& c = s.cases[k];
        if (!kinds::compares_trajectory(s, c) || ra.run.status != "ok" || rb.run.status != "ok") continue;
        if (ra.run.trajectory.frames.empty() || rb.run.trajectory.frames.empty()) continue;
        const int body = obs::moving_body(c);
        Difference position, velocity, spin;
        for (const Frame& f : ra.run.trajectory.frames) {
          BodySample other;
          if (!sample_at(rb.run.trajectory, body, f.time, other)) continue;
          const BodySample& mine = f.bodies[body];
          position.add((mine.position - other.position).norm());
          velocity.add((mine.velocity - other.velocity).norm());
          spin.add((mine.angular_velocity - other.angular_velocity).norm());
        }
        const std::pair<const char*, double> values[] = {
            {"traj_position_max", position.max},     {"traj_position_rms", position.rms()},
            {"traj_velocity_max", velocity.max},     {"traj_velocity_rms", velocity.rms()},
            {"traj_angular_velocity_max", spin.max}, {"traj_angular_velocity_rms", spin.rms()}};
        for (const auto& [metric, value] : values) {
          Row row;
          row.test = s.test;
          row.case_label = c.label;
          row.model = to_string(c.model);
          row.code = codes[a].code;
          row.variant = codes[a].variant;
          row.metric = metric;
          row.value = position.count > 0 ? value : kNaN;
          row.expected = 0.0;
          row.reference = code_label(codes[b]);
          row.tol = kNaN;
          row.abs_err = row.value;
          row.rel_err = kNaN;
          row.status = "info";
          row.note = fmt::format("moving body '{}', {} common frames aligned on {}'s times", c.bodies[body].name,
                                 position.count, code_label(codes[a]));
          rows.push_back(row);
        }
      }
    }
  }
  return rows;
}

std::vector<PairwiseEntry> pairwise_summary(const Scenario& s, const std::vector<CodeResults>& codes) {
  std::vector<PairwiseEntry> entries;
  for (std::size_t a = 0; a < codes.size(); ++a) {
    for (std::size_t b = a + 1; b < codes.size(); ++b) {
      std::map<std::string, PairwiseEntry> by_metric;
      for (std::size_t k = 0; k < s.cases.size(); ++k) {
        const CaseResult& ra = codes[a].results[k];
        const CaseResult& rb = codes[b].results[k];
        if (ra.run.status != "ok" || rb.run.status != "ok") continue;
        for (const auto& [metric, va] : ra.observables.values) {
          auto vb = rb.observables.values.find(metric);
          if (vb == rb.observables.values.end() || !std::isfinite(va) || !std::isfinite(vb->second)) continue;
          PairwiseEntry& e = by_metric[metric];
          e.max_abs_difference = std::max(e.max_abs_difference, std::abs(va - vb->second));
          ++e.compared;
        }
      }
      for (auto& [metric, e] : by_metric) {
        e.test = s.test;
        e.metric = metric;
        e.code_a = code_label(codes[a]);
        e.code_b = code_label(codes[b]);
        entries.push_back(e);
      }
    }
  }
  return entries;
}

std::string pairwise_markdown(const std::vector<PairwiseEntry>& entries) {
  std::string md = "## Pairwise summary\n\nMax |difference| of each metric between two codes, over the cases "
                   "and models both ran.\n\n| test | metric | code A | code B | max abs difference | compared |\n"
                   "|---|---|---|---|---|---|\n";
  for (const PairwiseEntry& e : entries)
    md += fmt::format("| {} | {} | {} | {} | {:.6g} | {} |\n", e.test, e.metric, e.code_a, e.code_b,
                      e.max_abs_difference, e.compared);
  return md + "\n";
}

}  // namespace demcheck
