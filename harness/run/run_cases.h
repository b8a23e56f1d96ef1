// Cases through the solver on a pool of workers, and the pool itself.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "harness/observe/observables.h"
#include "demcheck/core/results.h"
#include "harness/run/solver_runner.h"

namespace demcheck {

struct CaseResult {
  const Case* source = nullptr;
  RunOutput run;               // trajectory kept only when asked (run_cases keep_trajectories)
  Observables observables;
};

// Runs every case through the solver on up to `threads` threads. Results are in case order and do
// not depend on the thread count (each case is an independent simulation).
std::vector<CaseResult> run_cases(const std::vector<Case>& cases, int threads, bool keep_trajectories);

// Runs independent jobs on `threads` workers (each job writes only its own results, so the outcome
// does not depend on the thread count).
void run_parallel(const std::vector<std::function<void()>>& jobs, int threads);

// Default number of worker threads: the machine's core count.
int default_threads();

}  // namespace demcheck
