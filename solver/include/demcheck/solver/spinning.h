// Spinning (twisting) resistance (SPEC section 5; paper P-eq chrono_spin, chrono_rc).
#pragma once

#include <algorithm>
#include <cmath>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/rolling.h"

namespace demcheck::solver {

// Contact radius: two spheres r_c = sqrt(r_i^2 - x_c^2),
// x_c = (r_i^2 - r_j^2) / (2 (r_i + r_j - d_n)) + (r_i + r_j - d_n) / 2 (P-eq chrono_rc);
// against a flat plate r_c = sqrt(2 r_i d_n - d_n^2) (SPEC 5; not Chrono's thickness-dependent one).
inline double contact_radius(const ContactGeometry& g) {
  const double r_i = g.radius_i;
  const double d = g.overlap;
  if (g.j_is_plate) return std::sqrt(std::max(0.0, 2.0 * r_i * d - d * d));
  const double r_j = g.radius_j;
  const double distance = r_i + r_j - d;
  const double x_c = (r_i * r_i - r_j * r_j) / (2.0 * distance) + distance / 2.0;
  return std::sqrt(std::max(0.0, r_i * r_i - x_c * x_c));
}

// M_t = mu_t r_c |F_n| against the relative spin s = (w_j - w_i) . n: on i, +M_t sign(s) n; on j,
// the opposite. The paper divides by |w_j - w_i| (P-eq chrono_spin), which makes the torque depend on
// the rolling part of the relative rotation; we use the sign of the normal component, so the
// magnitude is mu_t r_c |F_n| as SPEC 5 states.
// No-reversal guard, as for rolling (rolling.h): the angular velocities are those predicted at the
// end of the step under every other load; the torques change s by -dt M_t (1/I_i + 1/I_j) sign(s),
// and a step that would overshoot zero brings the relative spin exactly to rest instead.
inline TorquePair spinning_torque(const ContactGeometry& g, const Vec3& predicted_angular_velocity_i,
                                  const Vec3& predicted_angular_velocity_j, double spinning_friction,
                                  double normal_force, const InverseInertia& inverse_inertia, double dt) {
  TorquePair t;
  if (spinning_friction <= 0.0 || normal_force == 0.0) return t;
  const double relative_spin = (predicted_angular_velocity_j - predicted_angular_velocity_i).dot(g.normal);
  if (relative_spin == 0.0) return t;
  const double response = inverse_inertia.body_i + inverse_inertia.body_j;
  double magnitude = spinning_friction * contact_radius(g) * std::abs(normal_force);
  if (response > 0.0) magnitude = std::min(magnitude, std::abs(relative_spin) / (dt * response));
  const Vec3 torque = std::copysign(magnitude, relative_spin) * g.normal;
  t.on_i = torque;
  t.on_j = -torque;
  return t;
}

}  // namespace demcheck::solver
