// Test 5, sliding (docs/physics.md sec. 7.5): a box pushed along a plate slides to rest.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::sliding {

// distance, stop_time
void observe(const Case& c, const Trajectory& t, Observables& o);
// distance, stop_time (|v| of the moving body); none for a cohesive pair
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::sliding
