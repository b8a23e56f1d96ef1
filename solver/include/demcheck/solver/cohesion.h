// Cohesion models (physics.md sec. 4, eqs. (37)-(41)).
// Each returns the magnitude of an attraction that acts along -n on body j
// while the bodies overlap.
#pragma once

#include <cmath>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

// F_c = C_1 (constant), C_2 sqrt(R) (DMT), A S^2 / (48 Omega^2) R (Perko); none gives 0.
inline double cohesion_force(const Cohesion& c, double radius_eff) {
  switch (c.model) {
    case CohesionModel::none: return 0.0;
    case CohesionModel::constant: return c.constant_force;
    case CohesionModel::dmt: return c.dmt_coefficient * std::sqrt(radius_eff);
    case CohesionModel::perko:
      return c.hamaker * c.cleanliness * c.cleanliness / (48.0 * c.separation * c.separation) * radius_eff;
  }
  return 0.0;
}

}  // namespace demcheck::solver
