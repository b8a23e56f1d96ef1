// The nightly time-step sweep (nightly.h).
#include "harness/history/nightly.h"

#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "harness/report/results_io.h"
#include "harness/report/case_outputs.h"
#include "harness/run/run_cases.h"

namespace demcheck {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Differences below this relative to |q| are below every tolerance of the table (round-off, or a
// value that does not depend on dt, such as a static overlap): no order is measured.
constexpr double kRoundOff = 1e-9;

Row info_row(const Case& c, const std::string& label, const std::string& metric, double value, double expected,
             const std::string& reference, const std::string& note) {
  Row r;
  r.test = c.test;
  r.case_label = label;
  r.model = to_string(c.model);
  r.code = "solver";
  r.metric = metric;
  r.value = value;
  r.expected = expected;
  r.reference = reference;
  r.tol = kNaN;  // reported, not asserted: grade makes it "info" and fills abs_err, rel_err
  r.note = note;
  grade(r);
  return r;
}

}  // namespace

std::vector<Row> dt_sweep_rows(const std::vector<Scenario>& scenarios, int threads) {
  constexpr std::size_t kLevels = std::size(kDtSweepFactors);
  std::vector<Case> cases;
  for (const Scenario& s : scenarios) {
    std::map<NormalModel, std::size_t> last;
    for (std::size_t k = 0; k < s.cases.size(); ++k) last[s.cases[k].model] = k;
    for (const auto& [model, k] : last)
      for (double factor : kDtSweepFactors) {
        Case c = s.cases[k];
        const int refine = static_cast<int>(std::lround(1.0 / factor));
        c.dt *= factor;
        c.record_every *= refine;
        cases.push_back(std::move(c));
      }
  }
  const std::vector<CaseResult> results = run_cases(cases, threads, false);

  std::vector<Row> rows;
  for (std::size_t k = 0; k + kLevels <= results.size(); k += kLevels) {
    const Case& base = cases[k];
    const std::string reference = fmt::format("solver dt={:g}", base.dt);
    const Observables& q0 = results[k].observables;
    for (std::size_t level = 1; level < kLevels; ++level) {
      const Case& c = cases[k + level];
      for (const auto& [metric, value] : results[k + level].observables.values) {
        const auto at_base = q0.values.find(metric);
        rows.push_back(info_row(c, fmt::format("{} dt={:g}", base.label, c.dt), metric, value,
                                at_base != q0.values.end() ? at_base->second : kNaN, reference,
                                results[k + level].run.status == "ok" ? "" : results[k + level].run.log));
      }
    }
    for (const auto& [metric, q1] : q0.values) {
      const auto f2 = results[k + 1].observables.values.find(metric);
      const auto f4 = results[k + 2].observables.values.find(metric);
      if (f2 == results[k + 1].observables.values.end() || f4 == results[k + 2].observables.values.end()) continue;
      const double d1 = std::abs(q1 - f2->second), d2 = std::abs(f2->second - f4->second);
      const double floor = kRoundOff * std::max({std::abs(q1), std::abs(f4->second), 1e-300});
      double order = kNaN;
      std::string note = "observed order log2(|q(dt) - q(dt/2)| / |q(dt/2) - q(dt/4)|)";
      if (!std::isfinite(d1) || !std::isfinite(d2))
        note = "not measured at every dt";
      else if (d1 <= floor || d2 <= floor)
        note = fmt::format("the values agree to 1e-9 relative ({:.3g}, {:.3g}): no discretisation error to measure", d1, d2);
      else
        order = std::log2(d1 / d2);
      rows.push_back(info_row(base, base.label + " dt sweep", "order_" + metric, order, 1.0, "first order", note));
    }
  }
  return rows;
}

}  // namespace demcheck
