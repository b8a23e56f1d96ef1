// Observables against closed forms, graded with the scenario file's tolerances.
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "demcheck/analytic/predict.h"
#include "demcheck/harness/results_io.h"
#include "demcheck/harness/verify.h"

namespace demcheck {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kSweepCase = "sweep";

const Tolerance* find_tolerance(const Scenario& s, const std::string& metric, const std::string& model) {
  for (const Tolerance& t : s.tolerances) {
    if (t.metric != metric) continue;
    if (t.models.empty()) return &t;
    for (const std::string& m : t.models)
      if (m == model) return &t;
  }
  return nullptr;
}

void append_note(std::string& note, const std::string& text) {
  if (text.empty()) return;
  if (!note.empty()) note += "; ";
  note += text;
}

using Expectations = std::map<std::string, analytic::Expectation>;

// One row per metric that was observed or predicted. A metric with a tolerance is asserted only
// where a closed form exists; everywhere else it is reported as "info".
void add_rows(std::vector<Row>& rows, const Scenario& s, const Case& c, const std::string& label,
              const Observables& observed, const Expectations& expected, const std::vector<std::string>& warnings) {
  std::set<std::string> metrics;
  for (const auto& [metric, value] : observed.values) metrics.insert(metric);
  for (const auto& [metric, value] : expected) metrics.insert(metric);
  for (const std::string& metric : metrics) {
    Row row;
    row.test = s.test;
    row.case_label = label;
    row.model = to_string(c.model);
    row.code = "solver";
    row.metric = metric;
    auto v = observed.values.find(metric);
    row.value = v != observed.values.end() ? v->second : kNaN;
    auto e = expected.find(metric);
    row.expected = e != expected.end() ? e->second.value : kNaN;
    row.reference = "analytic";
    row.tol = kNaN;
    const Tolerance* tol = find_tolerance(s, metric, row.model);
    if (tol != nullptr && std::isfinite(row.expected)) {
      row.tol = tol->value;
      row.tol_kind = tol->kind;
      append_note(row.note, tol->why);
    }
    if (e != expected.end()) append_note(row.note, e->second.note);
    auto n = observed.notes.find(metric);
    if (n != observed.notes.end()) append_note(row.note, n->second);
    auto file_note = s.notes.find(metric);
    if (file_note != s.notes.end()) append_note(row.note, file_note->second);
    for (const std::string& w : warnings) append_note(row.note, "warning: " + w);
    grade(row);
    rows.push_back(row);
  }
}

}  // namespace

std::vector<Row> compare_with_analytic(const Scenario& s, const std::vector<CaseResult>& results) {
  std::vector<Row> rows;
  for (const CaseResult& r : results) {
    const Case& c = *r.source;
    if (r.run.status != "ok") {
      Row row;
      row.test = s.test;
      row.case_label = c.label;
      row.model = to_string(c.model);
      row.code = "solver";
      row.metric = "run";
      row.value = row.expected = row.abs_err = row.rel_err = row.tol = kNaN;
      row.reference = "analytic";
      row.status = "failed";
      row.note = r.run.log;
      rows.push_back(row);
      continue;
    }
    add_rows(rows, s, c, c.label, r.observables, analytic::predict(c), r.run.warnings);
  }
  // Sweep-level metrics, one set per model.
  std::set<NormalModel> done;
  for (const CaseResult& first : results) {
    const NormalModel model = first.source->model;
    if (!done.insert(model).second) continue;
    std::vector<const Case*> cases;
    std::vector<Case> case_values;
    std::vector<const Observables*> observed;
    for (const CaseResult& r : results) {
      if (r.source->model != model || r.run.status != "ok") continue;
      cases.push_back(r.source);
      case_values.push_back(*r.source);
      observed.push_back(&r.observables);
    }
    Observables sweep = extract_sweep_observables(cases, observed);
    if (sweep.values.empty()) continue;
    // The onset of full sliding and the saturation of omega' are reported beside the rigid-body
    // threshold angle, never asserted against it (a compliant contact reaches them earlier).
    Expectations expected;
    const Expectations predicted = analytic::predict_sweep(case_values);
    auto threshold = predicted.find("threshold_angle_deg");
    if (threshold != predicted.end())
      for (const auto& [metric, value] : sweep.values)
        expected[metric] = {threshold->second.value, "rigid-body threshold " + threshold->second.note};
    add_rows(rows, s, *cases.front(), kSweepCase, sweep, expected, {});
  }
  return rows;
}

}  // namespace demcheck
