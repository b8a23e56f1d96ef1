// Cohesion laws (physics.md sec. 4.1). Each gives the magnitude F_c >= 0 of one material's attraction
// at the pair's effective radius R; it acts along -n on body j while the bodies overlap. A pair's F_c
// and the table of laws: cohesion_models.h.
#pragma once

#include <cmath>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

inline double no_cohesion(const Cohesion&, double) { return 0.0; }

// physics.md eq. (37): F_c = C_1.
inline double constant_cohesion(const Cohesion& c, double) { return c.constant_force; }

// physics.md eq. (38): F_c = C_2 sqrt(R) (Chrono's "DMT"; the DMT theory is linear in R, eq. (39)).
inline double dmt_cohesion(const Cohesion& c, double radius_eff) { return c.dmt_coefficient * std::sqrt(radius_eff); }

// physics.md eqs. (40), (41): F_c = C_3 R with C_3 = A S^2 / (48 Omega^2).
inline double perko_cohesion(const Cohesion& c, double radius_eff) {
  return c.hamaker * c.cleanliness * c.cleanliness / (48.0 * c.separation * c.separation) * radius_eff;
}

}  // namespace demcheck::solver
