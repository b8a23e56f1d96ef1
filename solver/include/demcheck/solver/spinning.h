// Spinning (twisting) resistance (physics.md sec. 5.3, eqs. (51)-(54)).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/rolling.h"

namespace demcheck::solver {

// Contact radius: two spheres r_c = sqrt(r_i^2 - x_c^2),
// x_c = (r_i^2 - r_j^2) / (2 (r_i + r_j - d_n)) + (r_i + r_j - d_n) / 2 (physics.md eq. (53));
// against a flat plate r_c = sqrt(2 r_i d_n - d_n^2) (physics.md eq. (54); not Chrono's thickness-dependent one).
template <class T>
T contact_radius(const ContactGeometryOf<T>& g) {
  const T r_i = g.radius_i;
  const T d = g.overlap;
  if (g.j_is_plate) return lanes::sqrt(lanes::max(T(0.0), T(T(2.0) * r_i * d - d * d)));
  const T r_j = g.radius_j;
  const T distance = r_i + r_j - d;
  const T x_c = (r_i * r_i - r_j * r_j) / (T(2.0) * distance) + distance / T(2.0);
  return lanes::sqrt(lanes::max(T(0.0), T(r_i * r_i - x_c * x_c)));
}

// M_t = mu_t r_c |F_n| against the relative spin s = (w_j - w_i) . n: on i, +M_t sign(s) n; on j,
// the opposite. The paper divides by |w_j - w_i| (Sunday et al. 2020, eq. 19), which makes the torque depend on
// the rolling part of the relative rotation; we use the sign of the normal component, so the
// magnitude is mu_t r_c |F_n| as physics.md eq. (52) states.
// No-reversal guard, as for rolling (rolling.h): the angular velocities are those predicted at the
// end of the step under every other load; the torques change s by -dt M_t (1/I_i + 1/I_j) sign(s),
// and a step that would overshoot zero brings the relative spin exactly to rest instead.
template <class T>
TorquePairOf<T> spinning_torque(const ContactGeometryOf<T>& g, const Vec3Of<T>& predicted_angular_velocity_i,
                                const Vec3Of<T>& predicted_angular_velocity_j,
                                std::type_identity_t<T> spinning_friction, std::type_identity_t<T> normal_force,
                                const InverseInertiaOf<T>& inverse_inertia, double dt) {
  const T relative_spin = lanes::dot(Vec3Of<T>(predicted_angular_velocity_j - predicted_angular_velocity_i), g.normal);
  const T response = inverse_inertia.body_i + inverse_inertia.body_j;
  const T limit = spinning_friction * contact_radius(g) * lanes::abs(normal_force);
  const T magnitude = lanes::select(
      response > T(0.0), lanes::min(limit, T(lanes::abs(relative_spin) / (T(dt) * response))), limit);
  const Vec3Of<T> torque = lanes::copysign(magnitude, relative_spin) * g.normal;
  // no torque without a coefficient, a normal force or a relative spin
  const TruthOf<T> acts = (spinning_friction > T(0.0)) & (normal_force != T(0.0)) & (relative_spin != T(0.0));
  TorquePairOf<T> t;
  t.on_i = lanes::select(acts, torque, lanes::zero<T>());
  t.on_j = lanes::select(acts, Vec3Of<T>(-torque), lanes::zero<T>());
  return t;
}

}  // namespace demcheck::solver
