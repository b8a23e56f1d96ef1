// Every scenario through every code, and the comparisons between them: each code against the closed
// forms, each reference against the solver, trajectory divergence, and the pairwise summary.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/harness/progress.h"
#include "demcheck/core/reference.h"
#include "demcheck/harness/code_registry.h"
#include "demcheck/core/results.h"
#include "demcheck/harness/verify.h"

namespace demcheck {

// One code's results on one scenario, aligned with Scenario::cases.
struct CodeResults {
  std::string code;                  // "solver", "lammps", "yade", "bullet", "chrono-recorded"
  std::string variant;               // "" or e.g. "naive"
  std::string description;
  std::vector<CaseResult> results;
  double wall_seconds = 0.0;         // the sum of its processes' wall times
  std::string missing;               // non-empty: the code is not installed here (why)
  std::string version;
};


struct MatrixOptions {
  int threads = 1;
  std::string work_dir;              // reference codes' inputs and logs go below this
  double timeout_seconds = 300.0;
  bool solver_only = false;
  bool many_body_solver = false;     // run the solver's cases through ParticleSystem (no box)
  std::vector<std::string> codes;    // run only these reference codes (by name); empty = all
  Progress* progress = nullptr;      // told of every job before the run and as each job finishes
};

// Runs every scenario through the solver and every reference code. Independent work (a solver case,
// a reference code's group of one scenario and one model) runs on `threads` workers; a reference group
// is one process. The result is [scenario][code], the solver at index 0.
// One scenario through one reference code, one group (process) per model, in this thread; the
// trajectories are kept. `context.work_dir` gets a folder per model. For `demcheck run --code`.
CodeResults run_reference(const Scenario& s, const ReferenceCode& code, const ReferenceContext& context);

std::vector<std::vector<CodeResults>> run_matrix(const std::vector<Scenario>& scenarios,
                                                 const MatrixOptions& options);

// Rows of one code against the closed forms (reference "analytic"), sweep-level metrics included.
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
