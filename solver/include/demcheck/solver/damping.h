// The dashpots of the normal force (physics.md sec. 2.2-2.5): the coefficient c of
// F_n = k_n delta^p - c delta^q v_n, computed once per body pair from the pair's restitution e.
// Which dashpot a normal model has: damping_models.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace demcheck::solver {

inline constexpr double kPi = 3.14159265358979323846;

// e -> 0 uses ln(eps): finite, near-critical damping instead of an infinite one (physics.md eq. (23)).
inline double log_restitution(double restitution) {
  return std::log(std::max(restitution, std::numeric_limits<double>::epsilon()));
}

// h(e) = -2 ln e / sqrt(ln^2 e + pi^2) * sqrt(5/6), the factor of the Hertz-type dashpots, normal
// and tangential (physics.md eq. (18)).
inline double hertz_damping_factor(double restitution) {
  const double log_e = log_restitution(restitution);
  constexpr double sqrt_5_6 = 0.91287092917527685576;  // sqrt(5/6)
  return -2.0 * log_e / std::sqrt(log_e * log_e + kPi * kPi) * sqrt_5_6;
}

// Hooke (physics.md eq. (15)): g_n = sqrt(4 M k_n / (1 + (pi / ln e)^2)), the damping of a linear
// oscillator that rebounds at e; e = 1 gives g_n = 0. Applied as g_n v_n (q = 0).
inline double hooke_damping(double mass_eff, double normal_stiffness, double restitution) {
  const double log_e = log_restitution(restitution);
  return log_e == 0.0 ? 0.0
                      : std::sqrt(4.0 * mass_eff * normal_stiffness / (1.0 + (kPi / log_e) * (kPi / log_e)));
}

// Hertz (physics.md eq. (19)): g_n = h(e) sqrt(3/2 M k_n), applied as g_n delta^(1/4) v_n (Tsuji).
inline double hertz_damping(double mass_eff, double normal_stiffness, double restitution) {
  return hertz_damping_factor(restitution) * std::sqrt(1.5 * mass_eff * normal_stiffness);
}

// Flores (physics.md eq. (21)): c_n = 8/5 k_n (1 - e) / (e v_o); this is 8/5 k_n (1 - e) / e, and
// the contact divides it by its own v_o. e is clamped to [0.01, 1 - eps] (physics.md eq. (23)).
inline double flores_damping(double normal_stiffness, double restitution) {
  constexpr double kMinRestitution = 0.01;
  const double e = std::clamp(restitution, kMinRestitution, 1.0 - std::numeric_limits<double>::epsilon());
  return 8.0 / 5.0 * normal_stiffness * (1.0 - e) / e;
}

}  // namespace demcheck::solver
