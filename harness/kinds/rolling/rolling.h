// Test 6, rolling (docs/physics.md sec. 7.6): a sphere pushed along a plate slides, rolls against
// the rolling torque and stops.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::rolling {

// slip_end_time, slip_end_speed, pure_rolling_time, stop_time, stop_distance, rolling_torque_mean,
// rolling_torque_spread
void observe(const Case& c, const Trajectory& t, Observables& o);
// the same but pure_rolling_time; only for a sphere launched without spin (the closed form starts
// from w = 0) and without cohesion
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::rolling
