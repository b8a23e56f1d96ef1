// Test 3, normal impact (docs/physics.md sec. 7.3): two spheres meet head-on; e' against the input e.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::normal_impact {

// e_out, contact_time, max_overlap, max_normal_force
void observe(const Case& c, const Trajectory& t, Observables& o);
// e_out; hertz with e == 1 also contact_time, max_overlap, max_normal_force
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::normal_impact
