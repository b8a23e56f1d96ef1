// Normal force models (physics.md sec. 2, eqs. (13)-(24)).
// All three share one form, F_n = k_n delta^p - g delta^q (v . n), with a
// model-specific stiffness, damping and exponents; the parameters are computed once per body pair.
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
  T damping = T(0.0);              // g_n  (hooke, hertz) or the Flores factor 8/5 k_n (1-e)/e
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

namespace detail {
constexpr double kPi = 3.14159265358979323846;
// e -> 0 uses ln(eps): finite, near-critical damping instead of an infinite one (physics.md sec. 2.5).
inline double log_restitution(double restitution) {
  return std::log(std::max(restitution, std::numeric_limits<double>::epsilon()));
}
// The factor -2 ln e / sqrt(ln^2 e + pi^2) * sqrt(5/6) of the Hertz-type damping (physics.md eq. (18)).
inline double hertz_damping_factor(double restitution) {
  const double log_e = log_restitution(restitution);
  constexpr double sqrt_5_6 = 0.91287092917527685576;  // sqrt(5/6)
  return -2.0 * log_e / std::sqrt(log_e * log_e + kPi * kPi) * sqrt_5_6;
}
}  // namespace detail

// Hooke (physics.md eqs. (14), (15)): k_n = 16/15 E* sqrt(R) (15 M v_c^2 / (16 E* sqrt(R)))^(1/5),
// g_n = sqrt(4 M k_n / (1 + (pi / ln e)^2)); e = 1 gives g_n = 0.
inline NormalParameters hooke_normal(double young_eff, double radius_eff, double mass_eff, double restitution,
                                     double characteristic_velocity) {
  NormalParameters p;
  const double sqrt_r = std::sqrt(radius_eff);
  p.stiffness = 16.0 / 15.0 * young_eff * sqrt_r *
                std::pow(15.0 * mass_eff * characteristic_velocity * characteristic_velocity /
                             (16.0 * young_eff * sqrt_r), 0.2);
  const double log_e = detail::log_restitution(restitution);
  p.damping = log_e == 0.0 ? 0.0
                           : std::sqrt(4.0 * mass_eff * p.stiffness /
                                       (1.0 + (detail::kPi / log_e) * (detail::kPi / log_e)));
  p.elastic_exponent = 1.0;
  p.damping_exponent = 0.0;
  return p;
}

// Hertz (physics.md eqs. (17), (19)): k_n = 4/3 E* sqrt(R),
// g_n = -2 ln e / sqrt(ln^2 e + pi^2) sqrt(5/6) sqrt(3/2 M k_n), applied as g_n delta^(1/4) v_n.
inline NormalParameters hertz_normal(double young_eff, double radius_eff, double mass_eff, double restitution) {
  NormalParameters p;
  p.stiffness = 4.0 / 3.0 * young_eff * std::sqrt(radius_eff);
  p.damping = detail::hertz_damping_factor(restitution) * std::sqrt(1.5 * mass_eff * p.stiffness);
  p.elastic_exponent = 1.5;
  p.damping_exponent = 0.25;
  return p;
}

// Flores (physics.md eqs. (20)-(22)): F_n = k_n delta^(3/2) - c_n delta^(3/2) v_n,
// c_n = 8/5 k_n (1 - e) / (e v_o); e clamped to [0.01, 1 - eps] (physics.md sec. 2.5).
inline NormalParameters flores_normal(double young_eff, double radius_eff, double restitution) {
  constexpr double kMinRestitution = 0.01;
  const double e = std::clamp(restitution, kMinRestitution, 1.0 - std::numeric_limits<double>::epsilon());
  NormalParameters p;
  p.stiffness = 4.0 / 3.0 * young_eff * std::sqrt(radius_eff);
  p.damping = 8.0 / 5.0 * p.stiffness * (1.0 - e) / e;
  p.elastic_exponent = 1.5;
  p.damping_exponent = 1.5;
  p.damping_divided_by_impact_speed = true;
  return p;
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
  // The attractive end of a Hooke or Hertz contact keeps e' = e (physics.md sec. 2.6); no_tension removes it.
  if (no_tension) f.dissipative = lanes::select(f.total() < T(0.0), T(-f.elastic), f.dissipative);
  return f;
}

inline NormalForce normal_force(const NormalParameters& p, double overlap, double normal_speed,
                                double impact_speed, bool no_tension) {
  return normal_force(p, overlap_roots(overlap), normal_speed, impact_speed, no_tension);
}

}  // namespace demcheck::solver
