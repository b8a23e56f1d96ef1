// Normal force (physics.md sec. 2). Every model has the form F_n = k_n delta^p - c delta^q (v . n)
// (physics.md eq. (13)): the stiffness k_n and the exponent p are the normal model's (here and
// normal_models.h), the damping c and q its dashpot's (damping.h, damping_models.h); the parameters
// are computed once per body pair.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "demcheck/solver/lanes.h"

namespace demcheck::solver {

// T is the lane type (lanes.h); the exponents and the Flores flag are the model's, the same in
// every lane.
template <class T>
struct NormalParametersOf {
  T stiffness = T(0.0);            // k_n  [N/m^p]
  T damping = T(0.0);              // g_n (hooke, hertz) or the Flores factor 8/5 k_n (1-e)/e
  double elastic_exponent = 1.0;   // p
  double damping_exponent = 0.0;   // q
  bool damping_divided_by_impact_speed = false;  // Flores: c_n = damping / v_o
};
using NormalParameters = NormalParametersOf<double>;

// delta^p for the exponents the models use, by square roots where p allows it (sqrt is exact to
// the last bit and ~4x cheaper than std::pow; the values agree with std::pow to ~1 ulp); any other
// exponent goes to std::pow.
inline double power(double x, double exponent) {
  if (exponent == 0.0) return 1.0;
  if (exponent == 1.0) return x;
  if (exponent == 0.5) return std::sqrt(x);
  if (exponent == 1.5) return x * std::sqrt(x);
  if (exponent == 0.25) return std::sqrt(std::sqrt(x));
  return std::pow(x, exponent);
}

// The overlap with its square and fourth roots, taken once per contact so that the normal and
// tangential laws share them (a Hertz contact needs delta^(3/2), delta^(1/4), delta^(1/2), delta^(1/4)).
template <class T>
struct OverlapRootsOf {
  T overlap = T(0.0);
  T root = T(0.0);         // sqrt(delta)
  T fourth_root = T(0.0);  // sqrt(sqrt(delta))
};
using OverlapRoots = OverlapRootsOf<double>;

template <class T>
OverlapRootsOf<T> overlap_roots(T overlap) {
  OverlapRootsOf<T> r;
  r.overlap = overlap;
  r.root = lanes::sqrt(overlap);
  r.fourth_root = lanes::sqrt(r.root);
  return r;
}

// delta^p from the roots: the same values as power(delta, p).
template <class T>
T power(const OverlapRootsOf<T>& r, double exponent) {
  if (exponent == 0.0) return T(1.0);
  if (exponent == 1.0) return r.overlap;
  if (exponent == 0.5) return r.root;
  if (exponent == 1.5) return r.overlap * r.root;
  if (exponent == 0.25) return r.fourth_root;
  return lanes::pow(r.overlap, exponent);
}

// Hooke (physics.md eq. (14)): k_n = 16/15 E* sqrt(R) (15 M v_c^2 / (16 E* sqrt(R)))^(1/5), the
// linear spring that reaches a Hertz contact's maximum overlap when both are hit at v_c.
inline double hooke_stiffness(double young_eff, double radius_eff, double mass_eff, double characteristic_velocity) {
  const double sqrt_r = std::sqrt(radius_eff);
  return 16.0 / 15.0 * young_eff * sqrt_r *
         std::pow(15.0 * mass_eff * characteristic_velocity * characteristic_velocity / (16.0 * young_eff * sqrt_r),
                  0.2);
}

// Hertz and Flores (physics.md eq. (17)): k_n = 4/3 E* sqrt(R), elastic force k_n delta^(3/2).
inline double hertz_stiffness(double young_eff, double radius_eff) {
  return 4.0 / 3.0 * young_eff * std::sqrt(radius_eff);
}

// The normal force on body j along n, split into its elastic and dissipative parts (positive =
// repulsive). `impact_speed` is v_o = |v . n| when the contact began (used by Flores only).
template <class T>
struct NormalForceOf {
  T elastic = T(0.0);
  T dissipative = T(0.0);
  T total() const { return elastic + dissipative; }
};
using NormalForce = NormalForceOf<double>;

template <class T>
NormalForceOf<T> normal_force(const NormalParametersOf<T>& p, const OverlapRootsOf<T>& overlap,
                              std::type_identity_t<T> normal_speed, std::type_identity_t<T> impact_speed,
                              bool no_tension) {
  NormalForceOf<T> f;
  f.elastic = p.stiffness * power(overlap, p.elastic_exponent);
  T damping = p.damping * power(overlap, p.damping_exponent);
  if (p.damping_divided_by_impact_speed) damping /= impact_speed;
  f.dissipative = -damping * normal_speed;
  // The attractive end of a Hooke or Hertz contact keeps e' = e (physics.md sec. 2.6); no_tension
  // removes it.
  if (no_tension) f.dissipative = lanes::select(f.total() < T(0.0), T(-f.elastic), f.dissipative);
  return f;
}

inline NormalForce normal_force(const NormalParameters& p, double overlap, double normal_speed,
                                double impact_speed, bool no_tension) {
  return normal_force(p, overlap_roots(overlap), normal_speed, impact_speed, no_tension);
}

}  // namespace demcheck::solver
