// The invariance rows: each code's run of a transformed copy of a case (harness/run/invariance.h)
// against the same code's run of the case itself, metric by metric (reference "invariance/<transform>",
// value = transformed, expected = untransformed).
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/results.h"
#include "harness/run/invariance.h"
#include "harness/run/matrix.h"

namespace demcheck::invariance {

// Relative tolerance: the transformed run differs from the untransformed one by round-off only (the
// permutation and the swap not even that, unless a code sums in body order), accumulated over the
// run, orders of magnitude below it.
inline constexpr double kRelativeTolerance = 1e-9;
// The absolute floor, as a fraction of the metric's scale from the case's physics (metric_scale): a
// value that vanishes in one frame (the lateral drift of a stack, exactly 0) is round-off of the scale's
// size in another, and a code's text output (LAMMPS dumps 12 digits) resolves no finer than 1e-12 of it.
inline constexpr double kFloorFraction = 1e-9;

// The scale of a metric of that dimension in case `c`, and its name for the note; 0 for an unknown
// dimension (no floor). L: the largest sphere radius or box half extent; V: the largest
// |v| + |w| L of a body at the start, or sqrt(|g| L) if larger; length L, speed V, spin V / L, time
// the run's duration, force M (|g| + V^2 / L) with M the largest mass, torque that force times L,
// angle 90 deg, ratio 1.
struct Scale {
  double value = 0.0;
  std::string name;
};
Scale metric_scale(const Case& c, const std::string& metric);

// One row: pass when |value - expected| <= max(kRelativeTolerance |expected|, kFloorFraction scale),
// or when both are NaN (neither run could measure it); else fail.
Row invariance_row(const Case& c, const std::string& label, const std::string& code, const std::string& variant,
                   Transform t, const std::string& metric, double value, double expected);

// The rows of one transformation over every scenario and code column of `matrix` (the untransformed
// run, whose columns `run.matrix` shares): per case and metric, sweep-level metrics included where
// every case of a model ran both ways; a "run" row, `unavailable` or `failed` with the reason, for a
// case that one of the two runs could not run or the Case cannot transform.
std::vector<Row> invariance_rows(const std::vector<Scenario>& scenarios,
                                 const std::vector<std::vector<CodeResults>>& matrix, const InvarianceRun& run);

}  // namespace demcheck::invariance
