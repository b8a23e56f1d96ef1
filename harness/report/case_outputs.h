// Per-case outputs of `demcheck run` and of the report: trajectories as CSV, observables as JSON.
#pragma once

#include <string>

#include "demcheck/core/trajectory.h"
#include "harness/run/run_cases.h"

namespace demcheck {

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

}  // namespace demcheck
