// Observables against closed forms and against other codes, graded with the scenario file's tolerances.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "harness/compare/compare.h"
#include "harness/run/matrix.h"
#include "harness/kinds/kinds.h"
#include "harness/report/results_io.h"

namespace demcheck {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kSweepCase = "sweep";

// The tolerance of this metric for the row's model and code: one that names the code wins over one
// that names no code (every code); a tolerance that lists models or codes applies to those only.
const Tolerance* find_tolerance(const std::vector<Tolerance>& tolerances, const std::string& metric,
                                const std::string& model, const std::string& code) {
  auto names = [](const std::vector<std::string>& list, const std::string& name) {
    return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
  };
  const Tolerance* for_every_code = nullptr;
  for (const Tolerance& t : tolerances) {
    if (t.metric != metric || !names(t.models, model) || !names(t.codes, code)) continue;
    if (!t.codes.empty()) return &t;
    if (for_every_code == nullptr) for_every_code = &t;
  }
  return for_every_code;
}

void append_note(std::string& note, const std::string& text) {
  if (text.empty()) return;
  if (!note.empty()) note += "; ";
  note += text;
}

using kinds::Expectations;

// What a set of rows is compared against: the closed forms, or another code's observables.
struct Against {
  std::string reference;                       // "analytic" or a code name
  const std::vector<Tolerance>* tolerances;    // the scenario's [tolerances] or [cross_tolerances]
};

Row base_row(const Scenario& s, const Case& c, const std::string& label, const CodeResults& code) {
  Row row;
  row.test = s.test;
  row.case_label = label;
  row.model = to_string(c.model);
  row.code = code.code;
  row.variant = code.variant;
  return row;
}

// One row per metric that was observed or expected. A metric with a tolerance is asserted only where
// an expected value exists; everywhere else it is reported as "info".
void add_rows(std::vector<Row>& rows, const Scenario& s, const Case& c, const std::string& label,
              const CodeResults& code, const Observables& observed, const Expectations& expected,
              const Against& against, const std::vector<std::string>& warnings) {
  std::set<std::string> metrics;
  for (const auto& [metric, value] : observed.values) metrics.insert(metric);
  for (const auto& [metric, value] : expected) metrics.insert(metric);
  for (const std::string& metric : metrics) {
    Row row = base_row(s, c, label, code);
    row.metric = metric;
    auto v = observed.values.find(metric);
    row.value = v != observed.values.end() ? v->second : kNaN;
    auto e = expected.find(metric);
    row.expected = e != expected.end() ? e->second.value : kNaN;
    row.reference = against.reference;
    row.tol = kNaN;
    const Tolerance* tol = find_tolerance(*against.tolerances, metric, row.model, code_label(row.code, row.variant));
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

// A case the code could not run: one row saying why ("unavailable" or "failed").
Row run_row(const Scenario& s, const CaseResult& r, const CodeResults& code, const std::string& reference) {
  Row row = base_row(s, *r.source, r.source->label, code);
  row.metric = "run";
  row.value = row.expected = row.abs_err = row.rel_err = row.tol = kNaN;
  row.reference = reference;
  row.status = r.run.status;
  row.note = r.run.log;
  return row;
}

// Sweep-level observables of one model's cases, for a kind that has them.
Observables sweep_observables(const CodeResults& code, NormalModel model) {
  std::vector<const Case*> cases;
  std::vector<const Observables*> observed;
  for (const CaseResult& r : code.results) {
    if (r.source->model != model || r.run.status != "ok") continue;
    cases.push_back(r.source);
    observed.push_back(&r.observables);
  }
  return extract_sweep_observables(cases, observed);
}

std::vector<NormalModel> models_of(const Scenario& s) {
  std::vector<NormalModel> models;
  for (const Case& c : s.cases)
    if (std::find(models.begin(), models.end(), c.model) == models.end()) models.push_back(c.model);
  return models;
}

const Case* first_case_of(const Scenario& s, NormalModel model) {
  for (const Case& c : s.cases)
    if (c.model == model) return &c;
  return nullptr;
}

Expectations as_expectations(const Observables& o) {
  Expectations e;
  for (const auto& [metric, value] : o.values) e[metric] = {value, ""};
  return e;
}

bool applies(const LiteratureValue& v, const std::string& label, const std::string& model) {
  auto names = [](const std::vector<std::string>& list, const std::string& name) {
    return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
  };
  // Without `cases`, every case but the sweep-level one (whose metrics differ).
  const bool case_named = v.cases.empty() ? label != kSweepCase : names(v.cases, label);
  return case_named && names(v.models, model);
}

// One row per published value that applies to this case and model: the code's value (NaN when it did
// not measure the metric, which fails) against the published one, the uncertainty as tolerance.
void add_literature_rows(std::vector<Row>& rows, const Scenario& s, const Case& c, const std::string& label,
                         const CodeResults& code, const Observables& observed) {
  for (const LiteratureValue& v : s.literature) {
    Row row = base_row(s, c, label, code);
    if (!applies(v, label, row.model)) continue;
    row.metric = v.metric;
    auto found = observed.values.find(v.metric);
    row.value = found != observed.values.end() ? found->second : kNaN;
    row.expected = v.value;
    row.reference = "literature";
    row.tol = v.uncertainty;
    row.tol_kind = v.relative ? "rel" : "abs";
    row.note = v.source;
    append_note(row.note, v.why);
    if (found == observed.values.end()) append_note(row.note, "this code does not measure " + v.metric);
    auto n = observed.notes.find(v.metric);
    if (n != observed.notes.end()) append_note(row.note, n->second);
    grade(row);
    rows.push_back(row);
  }
}

}  // namespace

std::vector<Row> compare_with_analytic(const Scenario& s, const CodeResults& code) {
  std::vector<Row> rows;
  const Against against{"analytic", &s.tolerances};
  for (const CaseResult& r : code.results) {
    if (r.run.status != "ok") {
      rows.push_back(run_row(s, r, code, against.reference));
      continue;
    }
    add_rows(rows, s, *r.source, r.source->label, code, r.observables, kinds::predict(*r.source), against,
             r.run.warnings);
    add_literature_rows(rows, s, *r.source, r.source->label, code, r.observables);
  }
  for (NormalModel model : models_of(s)) {
    const Observables sweep = sweep_observables(code, model);
    if (sweep.values.empty()) continue;
    std::vector<Case> cases;
    for (const Case& c : s.cases)
      if (c.model == model) cases.push_back(c);
    add_rows(rows, s, *first_case_of(s, model), kSweepCase, code, sweep, kinds::predict_sweep(cases), against, {});
    add_literature_rows(rows, s, *first_case_of(s, model), kSweepCase, code, sweep);
  }
  apply_expected_divergences(s, rows);
  return rows;
}

std::vector<Row> compare_codes(const Scenario& s, const CodeResults& code, const CodeResults& reference) {
  std::vector<Row> rows;
  const std::string reference_name = code_label(reference.code, reference.variant);
  const Against against{reference_name, &s.cross_tolerances};
  for (std::size_t k = 0; k < code.results.size(); ++k) {
    const CaseResult& mine = code.results[k];
    const CaseResult& theirs = reference.results[k];
    if (mine.run.status != "ok" || theirs.run.status != "ok") continue;  // shown by the analytic rows
    Observables observed = mine.observables;
    Expectations expected = as_expectations(theirs.observables);
    // Only metrics both codes measured are compared.
    for (auto it = observed.values.begin(); it != observed.values.end();)
      it = expected.count(it->first) ? std::next(it) : observed.values.erase(it);
    for (auto it = expected.begin(); it != expected.end();)
      it = observed.values.count(it->first) ? std::next(it) : expected.erase(it);
    add_rows(rows, s, *mine.source, mine.source->label, code, observed, expected, against, {});
  }
  for (NormalModel model : models_of(s)) {
    const Observables mine = sweep_observables(code, model);
    const Observables theirs = sweep_observables(reference, model);
    if (mine.values.empty() || theirs.values.empty()) continue;
    add_rows(rows, s, *first_case_of(s, model), kSweepCase, code, mine, as_expectations(theirs),
             against, {});
  }
  apply_expected_divergences(s, rows);
  return rows;
}

std::vector<Row> compare_recorded(const Scenario& s, const Case& c, const std::string& code,
                                  const std::string& variant, const Observables& recorded,
                                  const Observables* solver, const std::string& note) {
  CodeResults stub;
  stub.code = code;
  stub.variant = variant;
  std::vector<Row> rows;
  // Only what was recorded is compared: a closed form for a metric the run did not record is no row.
  Expectations predicted = kinds::predict(c);
  for (auto it = predicted.begin(); it != predicted.end();)
    it = recorded.values.count(it->first) ? std::next(it) : predicted.erase(it);
  add_rows(rows, s, c, c.label, stub, recorded, predicted, {"analytic", &s.tolerances}, {});
  if (solver != nullptr) {
    Observables common = recorded;
    Expectations expected = as_expectations(*solver);
    for (auto it = common.values.begin(); it != common.values.end();)
      it = expected.count(it->first) ? std::next(it) : common.values.erase(it);
    for (auto it = expected.begin(); it != expected.end();)
      it = common.values.count(it->first) ? std::next(it) : expected.erase(it);
    add_rows(rows, s, c, c.label, stub, common, expected, {"solver", &s.cross_tolerances}, {});
  }
  for (Row& row : rows) append_note(row.note, note);
  apply_expected_divergences(s, rows);
  return rows;
}

void apply_expected_divergences(const Scenario& s, std::vector<Row>& rows) {
  auto listed = [](const std::vector<std::string>& list, const std::string& item) {
    return list.empty() || std::find(list.begin(), list.end(), item) != list.end();
  };
  for (Row& row : rows) {
    if (row.status != "fail") continue;
    for (const ExpectedDivergence& d : s.expected_divergences) {
      if (d.code != row.code || d.variant != row.variant) continue;
      if (!listed(d.metrics, row.metric) || !listed(d.models, row.model)) continue;
      row.status = "expected_divergence";
      append_note(row.note, "expected divergence: " + d.reason);
      break;
    }
  }
}

}  // namespace demcheck
