// Running scenarios and building the divergence table: the only place that compares.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/harness/observables.h"
#include "demcheck/core/results.h"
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

// A trajectory as CSV: one row per (frame, body): t, body, position, velocity, angular velocity,
// force, torque; and one row per (frame, contact point) with overlap, normal, the forces on j, the
// torques on i and the sliding flag. Headers in docs/report-data.md. Times always round-trip; the
// other numbers have `digits` significant digits (17: they round-trip too).
constexpr int kRoundTripDigits = 17;
std::string bodies_csv(const Trajectory& t, int digits = kRoundTripDigits);
std::string contacts_csv(const Trajectory& t, int digits = kRoundTripDigits);

// Every character outside [A-Za-z0-9._-] replaced by '_': file and folder names of `run` and of
// the report, e.g. "hertz_e_0.500" for model hertz, case "e=0.500".
std::string file_slug(const std::string& text);

// Writes per case DIR/<model>_<label>/trajectory.csv, contacts.csv and observables.json.
void write_case_outputs(const CaseResult& result, const std::string& dir);

// Runs independent jobs on `threads` workers (each job writes only its own results, so the outcome
// does not depend on the thread count).
void run_parallel(const std::vector<std::function<void()>>& jobs, int threads);

// Default number of worker threads: the machine's core count.
int default_threads();

}  // namespace demcheck
