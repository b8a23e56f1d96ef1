// Test 1, the stack (docs/physics.md sec. 7.1): spheres dropped in a column onto a plate come to rest
// stacked, each contact carrying the weight above it.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::stack {

// lateral_drift_max, spin_max, max_speed_end, overlap_<lower>_<upper>
void observe(const Case& c, const Trajectory& t, Observables& o);
// overlap_<lower>_<upper> for each touching pair of the column on the plate (ordered by height along
// the plate normal), load = weight of all spheres above the contact; lateral_drift_max = 0,
// spin_max = 0; none for a cohesive pair
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::stack
