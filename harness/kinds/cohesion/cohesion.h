// Test 2, cohesion (docs/physics.md sec. 7.2): two spheres held by cohesion; gravity then pulls the
// lower one away, or not.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::cohesion {

// held (1/0), settled_elastic_force, settled_net_force, min_overlap
void observe(const Case& c, const Trajectory& t, Observables& o);
// held (1, 0, or NaN at the knife edge), settled_elastic_force and settled_net_force when held
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::cohesion
