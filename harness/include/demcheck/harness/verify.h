// Running scenarios and building the divergence table: the only place that compares.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "demcheck/harness/case.h"
#include "demcheck/harness/observables.h"
#include "demcheck/harness/results.h"
#include "demcheck/harness/runner.h"

namespace demcheck {

struct CaseResult {
  const Case* source = nullptr;
  RunOutput run;               // trajectory kept only when asked (run_cases keep_trajectories)
  Observables observables;
};

// Runs every case through the solver on up to `threads` threads. Results are in case order and do
// not depend on the thread count (each case is an independent simulation).
std::vector<CaseResult> run_cases(const std::vector<Case>& cases, int threads, bool keep_trajectories);

// Writes per case DIR/<model>_<label>/trajectory.csv, contacts.csv and observables.json.
void write_case_outputs(const CaseResult& result, const std::string& dir);

// Runs independent jobs on `threads` workers (each job writes only its own results, so the outcome
// does not depend on the thread count).
void run_parallel(const std::vector<std::function<void()>>& jobs, int threads);

// Default number of worker threads: the machine's core count.
int default_threads();

}  // namespace demcheck
