#include "harness/compare/invariance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "harness/kinds/kinds.h"
#include "harness/observe/observables.h"
#include "harness/report/results_io.h"

namespace demcheck::invariance {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kSweepCase = "sweep";
constexpr double kAngleScaleDeg = 90.0;  // the range of an impact angle

double body_size(const BodySpec& b) {
  if (b.shape == Shape::sphere) return b.radius;
  if (b.shape == Shape::box) return b.half_extents.cwiseAbs().maxCoeff();
  return 0.0;  // a plate has no size
}

Row base_row(const Case& c, const std::string& label, const std::string& code, const std::string& variant,
             Transform t) {
  Row row;
  row.test = c.test;
  row.case_label = label;
  row.model = to_string(c.model);
  row.code = code;
  row.variant = variant;
  row.reference = reference_of(t);
  return row;
}

Row run_row(const Case& c, const CodeResults& code, Transform t, const std::string& status, const std::string& note) {
  Row row = base_row(c, c.label, code.code, code.variant, t);
  row.metric = "run";
  row.value = row.expected = row.abs_err = row.rel_err = row.tol = kNaN;
  row.status = status;
  row.note = note;
  return row;
}

// Every metric of either run, one row each.
void add_metric_rows(std::vector<Row>& rows, const Case& c, const std::string& label, const CodeResults& code,
                     Transform t, const Observables& untransformed, const Observables& transformed) {
  std::set<std::string> metrics;
  for (const auto& [metric, value] : untransformed.values) metrics.insert(metric);
  for (const auto& [metric, value] : transformed.values) metrics.insert(metric);
  for (const std::string& metric : metrics) {
    const auto u = untransformed.values.find(metric);
    const auto v = transformed.values.find(metric);
    rows.push_back(invariance_row(c, label, code.code, code.variant, t, metric,
                                  v != transformed.values.end() ? v->second : kNaN,
                                  u != untransformed.values.end() ? u->second : kNaN));
  }
}

std::vector<NormalModel> models_of(const Scenario& s) {
  std::vector<NormalModel> models;
  for (const Case& c : s.cases)
    if (std::find(models.begin(), models.end(), c.model) == models.end()) models.push_back(c.model);
  return models;
}

}  // namespace

Scale metric_scale(const Case& c, const std::string& metric) {
  double length = 0.0, mass = 0.0, speed = 0.0;
  for (const BodySpec& b : c.bodies) {
    length = std::max(length, body_size(b));
    mass = std::max(mass, b.mass);
  }
  if (!(length > 0.0)) length = 1.0;  // no body with a size: metres
  for (const BodySpec& b : c.bodies)
    speed = std::max(speed, b.velocity.norm() + b.angular_velocity.norm() * std::max(body_size(b), length));
  speed = std::max(speed, std::sqrt(c.gravity.norm() * length));
  if (!(speed > 0.0)) speed = length / c.duration;
  const double force = mass * (c.gravity.norm() + speed * speed / length);
  switch (kinds::dimension_of(c, metric)) {
    case kinds::Dimension::ratio: return {1.0, "1 (a ratio)"};
    case kinds::Dimension::length: return {length, fmt::format("L = {:.6g} m (largest body size)", length)};
    case kinds::Dimension::speed: return {speed, fmt::format("V = {:.6g} m/s (largest body speed)", speed)};
    case kinds::Dimension::spin: return {speed / length, fmt::format("V / L = {:.6g} rad/s", speed / length)};
    case kinds::Dimension::time: return {c.duration, fmt::format("the duration {:.6g} s", c.duration)};
    case kinds::Dimension::force: return {force, fmt::format("M (|g| + V^2 / L) = {:.6g} N", force)};
    case kinds::Dimension::torque:
      return {force * length, fmt::format("M (|g| + V^2 / L) L = {:.6g} N m", force * length)};
    case kinds::Dimension::angle_deg: return {kAngleScaleDeg, "90 deg"};
    case kinds::Dimension::unknown: break;
  }
  return {0.0, "none (the kind declares no dimension for this metric)"};
}

Row invariance_row(const Case& c, const std::string& label, const std::string& code, const std::string& variant,
                   Transform t, const std::string& metric, double value, double expected) {
  Row row = base_row(c, label, code, variant, t);
  row.metric = metric;
  row.value = value;
  row.expected = expected;
  row.tol = kRelativeTolerance;
  row.tol_kind = "rel";
  const Scale scale = metric_scale(c, metric);
  const double floor = kFloorFraction * scale.value;
  row.note = fmt::format("{} copy against the untransformed run of the same code; relative {:g}, absolute floor "
                         "{:g} x {} = {:.3g}",
                         to_string(t), kRelativeTolerance, kFloorFraction, scale.name, floor);
  grade(row);
  if (std::isnan(value) && std::isnan(expected)) {
    row.status = "pass";
    row.note += "; neither run measured it";
  } else if (row.status == "fail" && std::abs(row.abs_err) <= floor) {
    row.status = "pass";
  }
  return row;
}

std::vector<Row> invariance_rows(const std::vector<Scenario>& scenarios,
                                 const std::vector<std::vector<CodeResults>>& matrix, const InvarianceRun& run) {
  const Transform t = run.cases.transform;
  std::vector<Row> rows;
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    const Scenario& s = scenarios[si];
    const std::vector<std::size_t>& index = run.cases.index[si];
    for (std::size_t ci = 0; ci < matrix[si].size(); ++ci) {
      const CodeResults& before = matrix[si][ci];
      const CodeResults& after = run.matrix[si][ci];
      for (const auto& [k, reason] : run.cases.unavailable[si])
        rows.push_back(run_row(s.cases[k], before, t, "unavailable", reason));
      // Per model: whether every case of the model ran both ways (then its sweep metrics are compared).
      std::vector<NormalModel> complete = models_of(s);
      for (std::size_t n = 0; n < index.size(); ++n) {
        const Case& c = s.cases[index[n]];
        const CaseResult& u = before.results[index[n]];
        const CaseResult& v = after.results[n];
        const bool ran = u.run.status == "ok" && v.run.status == "ok";
        if (!ran) complete.erase(std::remove(complete.begin(), complete.end(), c.model), complete.end());
        if (u.run.status != "ok")
          rows.push_back(run_row(c, before, t, "unavailable",
                                 fmt::format("the untransformed case did not run ({}): {}", u.run.status, u.run.log)));
        else if (v.run.status != "ok")
          rows.push_back(run_row(c, before, t, v.run.status, v.run.log));
        else
          add_metric_rows(rows, c, c.label, before, t, u.observables, v.observables);
      }
      for (const auto& [k, reason] : run.cases.unavailable[si])
        complete.erase(std::remove(complete.begin(), complete.end(), s.cases[k].model), complete.end());
      for (NormalModel model : complete) {
        std::vector<const Case*> cases_before, cases_after;
        std::vector<const Observables*> observed_before, observed_after;
        for (std::size_t n = 0; n < index.size(); ++n) {
          if (s.cases[index[n]].model != model) continue;
          cases_before.push_back(&s.cases[index[n]]);
          observed_before.push_back(&before.results[index[n]].observables);
          cases_after.push_back(&run.cases.scenarios[si].cases[n]);
          observed_after.push_back(&after.results[n].observables);
        }
        if (cases_before.empty()) continue;
        const Observables sweep_before = extract_sweep_observables(cases_before, observed_before);
        const Observables sweep_after = extract_sweep_observables(cases_after, observed_after);
        if (sweep_before.values.empty() && sweep_after.values.empty()) continue;
        add_metric_rows(rows, *cases_before.front(), kSweepCase, before, t, sweep_before, sweep_after);
      }
    }
  }
  return rows;
}

}  // namespace demcheck::invariance
