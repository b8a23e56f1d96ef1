// Pair mixing and effective values (physics.md sec. 1.3-1.4, eqs. (7)-(11)).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// R = (1/r_i + 1/r_j)^-1; a plate has r_j = infinity, so R = r_i.
inline double effective_radius(double radius_i, double radius_j) {
  return 1.0 / (1.0 / radius_i + 1.0 / radius_j);
}

// M = (1/m_i + 1/m_j)^-1; a plate or a fixed body has infinite mass, so M = m_i.
inline double effective_mass(double mass_i, double mass_j) {
  return 1.0 / (1.0 / mass_i + 1.0 / mass_j);
}

// E* = ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)^-1
inline double effective_young(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.young + (1.0 - b.poisson * b.poisson) / b.young);
}

// G* = (2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j)^-1. This is Mindlin's
// 1/G* = sum (2 - nu)/G with G = E/(2(1 + nu)); the paper prints 2(2 + nu)(1 - nu), a typo (physics.md sec. 1.3).
inline double effective_shear(const Material& a, const Material& b) {
  auto term = [](const Material& m) { return 2.0 * (2.0 - m.poisson) * (1.0 + m.poisson) / m.young; };
  return 1.0 / (term(a) + term(b));
}

// Mixed coefficients of a pair: the minimum of the two materials' values (Chrono's rule, physics.md sec. 1).
struct PairCoefficients {
  double restitution = 0.0;
  double friction = 0.0;
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;
  Cohesion cohesion;  // the weaker material's cohesion (the one with the smaller constant/coefficient)
};

inline PairCoefficients mix(const Material& a, const Material& b) {
  PairCoefficients p;
  p.restitution = std::min(a.restitution, b.restitution);
  p.friction = std::min(a.friction, b.friction);
  p.rolling_friction = std::min(a.rolling_friction, b.rolling_friction);
  p.spinning_friction = std::min(a.spinning_friction, b.spinning_friction);
  // Cohesion only acts when both materials name the same model; its parameters are the minima.
  if (a.cohesion.model == b.cohesion.model) {
    p.cohesion.model = a.cohesion.model;
    p.cohesion.constant_force = std::min(a.cohesion.constant_force, b.cohesion.constant_force);
    p.cohesion.dmt_coefficient = std::min(a.cohesion.dmt_coefficient, b.cohesion.dmt_coefficient);
    p.cohesion.hamaker = std::min(a.cohesion.hamaker, b.cohesion.hamaker);
    p.cohesion.cleanliness = std::min(a.cohesion.cleanliness, b.cohesion.cleanliness);
    p.cohesion.separation = std::max(a.cohesion.separation, b.cohesion.separation);  // larger gap = weaker
  }
  return p;
}

}  // namespace demcheck::solver
