// A settling bed (docs/physics.md sec. 8.3): a cloud of spheres poured into a container of plates,
// run until its kinetic energy is below [stop].kinetic_energy.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::settling {

// settle_time, kinetic_energy_end, container_load_ratio, bed_height, packing_fraction,
// coordination_number, escaped
void observe(const Case& c, const Trajectory& t, Observables& o);
// container_load_ratio, escaped
Expectations predict(const Case& c);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::settling
