// The comparisons, the only place that compares: each code against the closed forms, each reference
// against the solver, recorded runs, trajectory divergence between codes, the scenario's expected
// divergences, and the pairwise summary.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/results.h"
#include "harness/observe/observables.h"
#include "harness/run/matrix.h"

namespace demcheck {

// Rows of one code against the closed forms (reference "analytic"), sweep-level metrics included, and
// against the scenario's published values (reference "literature", [literature.METRIC]).
std::vector<Row> compare_with_analytic(const Scenario& s, const CodeResults& code);

// Rows of `code` against `reference` (same cases), graded with the scenario's [cross_tolerances].
std::vector<Row> compare_codes(const Scenario& s, const CodeResults& code, const CodeResults& reference);

// Rows of a recorded code (observables without a trajectory, e.g. Chrono's recorded runs) on case `c`:
// against the closed forms and, if given, against the solver's observables of the same case.
// `note` (parameter mismatches, provenance) is appended to every row.
std::vector<Row> compare_recorded(const Scenario& s, const Case& c, const std::string& code,
                                  const std::string& variant, const Observables& recorded,
                                  const Observables* solver, const std::string& note);

// Max and RMS difference of the moving body's position, velocity and angular velocity between every
// two codes, on the cases whose trajectories are compared (kinds::compares_trajectory), aligned on the
// first code's frame times.
std::vector<Row> trajectory_divergence(const Scenario& s, const std::vector<CodeResults>& codes);

// Rows that fail and match one of the scenario's [expected_divergences] become "expected_divergence"
// with the reason appended to their note.
void apply_expected_divergences(const Scenario& s, std::vector<Row>& rows);

// The pairwise summary: per test and metric, the max |difference| between every two codes over the
// cases and models both have (sweep-level metrics included).
struct PairwiseEntry {
  std::string test, metric, code_a, code_b;  // codes as "name" or "name (variant)"
  double max_abs_difference = 0.0;
  int compared = 0;                          // (case, model) pairs with both values
};
std::vector<PairwiseEntry> pairwise_summary(const Scenario& s, const std::vector<CodeResults>& codes);
std::string pairwise_markdown(const std::vector<PairwiseEntry>& entries);

}  // namespace demcheck
