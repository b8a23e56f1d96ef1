// Effective values of a body pair (physics.md sec. 1.3) and the pair's mixed coefficients
// (physics.md sec. 1.4, sec. 4.3).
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
// 1/G* = sum (2 - nu)/G with G = E/(2(1 + nu)); the paper prints 2(2 + nu)(1 - nu), a typo
// (physics.md sec. 1.3).
inline double effective_shear(const Material& a, const Material& b) {
  auto term = [](const Material& m) { return 2.0 * (2.0 - m.poisson) * (1.0 + m.poisson) / m.young; };
  return 1.0 / (term(a) + term(b));
}

// Effective values of one body pair, computed once at setup.
struct PairProperties {
  double young_eff = 0.0;          // E*
  double shear_eff = 0.0;          // G*
  double radius_eff = 0.0;         // R
  double mass_eff = 0.0;           // M
  double restitution = 0.0;        // e (mixed)
  double characteristic_velocity = 1.0;  // v_c (Hooke stiffness)
};

// The mixed coefficients of a pair, each by its sub-model's rule (the registries' `mixing`).
struct PairCoefficients {
  double restitution = 0.0;        // e
  double friction = 0.0;           // mu_s
  double rolling_friction = 0.0;   // mu_r
  double spinning_friction = 0.0;  // mu_t
  double cohesion_force = 0.0;     // F_c [N], a constant of the pair (cohesion_models.h)
};

}  // namespace demcheck::solver
