// Every scenario through every code: the matrix of scenarios x codes on a pool of workers, and one
// scenario through one reference code. The comparisons of its results: harness/compare/compare.h.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "harness/run/progress.h"
#include "demcheck/core/reference.h"
#include "harness/run/code_registry.h"
#include "demcheck/core/results.h"
#include "harness/run/run_cases.h"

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

}  // namespace demcheck
