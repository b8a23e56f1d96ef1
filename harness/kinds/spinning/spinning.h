// Test 7, spinning (docs/physics.md sec. 7.7): a sphere spun about the contact normal, on a plate or
// on a sphere that does not move, stops against the spinning torque.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::spinning {

// spin_stop_time, spin_torque_mean, spin_torque_spread, static_overlap
void observe(const Case& c, const Trajectory& t, Observables& o);
// the same (R and M of the pair, load m g, w0 = |w . n|, r_c of a plate or of two spheres); none for a
// cohesive pair
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::spinning
