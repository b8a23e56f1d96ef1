// A recorded code's runs as its column of the table (recorded, never live).
#include <fmt/format.h>

#include <limits>

#include "harness/compare/compare.h"
#include "harness/run/matrix.h"
#include "harness/compare/recorded.h"
#include "harness/report/results_io.h"

namespace demcheck {

namespace {

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace

std::vector<Row> recorded_rows(const ReferenceCode& code, const std::vector<Scenario>& scenarios,
                               const std::vector<std::vector<CodeResults>>& matrix) {
  std::vector<Row> rows;
  for (const RecordedCase& rc : code.recorded(scenarios)) {
    Observables recorded;
    recorded.values = rc.values;
    recorded.notes = rc.notes;
    std::string note = "recorded run (" + rc.source + "), not live";
    if (!rc.parameter_mismatches.empty())
      note += "; parameters differ from ours: " + join(rc.parameter_mismatches, "; ");
    bool matched = false;
    for (std::size_t si = 0; si < scenarios.size() && rc.matched && !matched; ++si) {
      const Scenario& s = scenarios[si];
      for (std::size_t k = 0; k < s.cases.size(); ++k) {
        const Case& c = s.cases[k];
        if (c.test != rc.test || c.label != rc.case_label || to_string(c.model) != rc.model) continue;
        const CaseResult& solver = matrix[si][0].results[k];
        const std::vector<Row> some = compare_recorded(s, c, code.name, rc.variant, recorded,
                                                       solver.run.status == "ok" ? &solver.observables : nullptr,
                                                       note);
        rows.insert(rows.end(), some.begin(), some.end());
        matched = true;
        break;
      }
    }
    if (matched) continue;
    // No case of ours has these parameters: reported as recorded, nothing to grade or compare with.
    for (const auto& [metric, value] : rc.values) {
      Row row;
      row.test = rc.test;
      row.case_label = rc.case_label;
      row.model = rc.model;
      row.code = code.name;
      row.variant = rc.variant;
      row.metric = metric;
      row.value = value;
      row.expected = row.tol = std::numeric_limits<double>::quiet_NaN();
      row.reference = "analytic";
      row.note = note;
      auto n = rc.notes.find(metric);
      if (n != rc.notes.end()) row.note += "; " + n->second;
      grade(row);
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace demcheck
