// The nightly run's extended checks beyond the verify matrix: a time-step sweep of every test with
// the observed order of accuracy of each observable. (The finer angle sweeps near the threshold come
// from the scenario files' sweep.nightly_ranges.)
#pragma once

#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/results.h"

namespace demcheck {

// The time steps of the sweep, as fractions of the scenario's dt.
constexpr double kDtSweepFactors[] = {1.0, 0.5, 0.25};

// For every scenario and model, its last case (the largest sweep value) is run by the solver at dt,
// dt/2 and dt/4 (record_every scaled so the frames keep their times). Rows, code "solver", all
// "info" (not asserted):
//  - case "<label> dt=<value>", each metric at that dt, expected = the value at the scenario's dt,
//    reference "solver dt=<scenario dt>";
//  - case "<label> dt sweep", metric "order_<metric>", the observed order
//    p = log2(|q(dt) - q(dt/2)| / |q(dt/2) - q(dt/4)|), expected 1 (semi-implicit Euler is first
//    order), reference "first order"; NaN (with the reason) when the differences are at round-off.
std::vector<Row> dt_sweep_rows(const std::vector<Scenario>& scenarios, int threads);

}  // namespace demcheck
