// Test 7, spinning (docs/physics.md sec. 7.7): a sphere spun about the plate normal stops against the
// spinning torque.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::spinning {

// spin_stop_time, spin_torque_mean, spin_torque_spread, static_overlap
void observe(const Case& c, const Trajectory& t, Observables& o);
// the same (flat plate, R = r, M = m, load m g, w0 = |w . n|); none for a cohesive pair
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::spinning
