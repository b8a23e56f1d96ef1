// Rolling resistance (SPEC section 5; paper P-eq chrono_roll, chrono_vrot, chono_full_rotwf).
#pragma once

#include <algorithm>
#include <cmath>

#include "demcheck/solver/geometry.h"

namespace demcheck::solver {

// How strongly a torque about an axis changes each body's angular velocity: 1/I (0 if fixed).
struct InverseInertia {
  double body_i = 0.0;
  double body_j = 0.0;
};

struct TorquePair {
  Vec3 on_i = Vec3::Zero();
  Vec3 on_j = Vec3::Zero();
};

// v_rot = r_i (w_i x n) - r_j (w_j x n). M_r = mu_r r |F_n| against the relative rolling:
// on i, -mu_r r_i |F_n| u; on j, +mu_r r_j |F_n| u, with u = n x v_rot / |v_rot| (P-eq chrono_roll).
// A plate (r_j infinite) takes no torque.
//
// No-reversal guard: the angular velocities passed in are those the bodies would reach at the end of
// this step under every other load (w + dt I^-1 T_other). The rolling torque changes v_rot by
// -dt lambda (r_i^2/I_i + r_j^2/I_j) along v_rot/|v_rot| (lambda = mu_r |F_n|); if that would
// overshoot zero, lambda is reduced so that the relative rolling ends the step exactly at rest.
// Near rest the torque therefore acts as static rolling resistance (up to mu_r r |F_n|) instead of
// switching off below a threshold speed, which would let the stored tangential spring roll the
// sphere back.
inline TorquePair rolling_torque(const ContactGeometry& g, const Vec3& predicted_angular_velocity_i,
                                 const Vec3& predicted_angular_velocity_j, double rolling_friction,
                                 double normal_force, const InverseInertia& inverse_inertia, double dt) {
  TorquePair t;
  if (rolling_friction <= 0.0 || normal_force == 0.0) return t;
  const double lever_j = g.j_is_plate ? 0.0 : g.radius_j;
  const Vec3 rolling_velocity = g.radius_i * predicted_angular_velocity_i.cross(g.normal) -
                                lever_j * predicted_angular_velocity_j.cross(g.normal);
  const double speed = rolling_velocity.norm();
  if (speed == 0.0) return t;
  const double response =
      g.radius_i * g.radius_i * inverse_inertia.body_i + lever_j * lever_j * inverse_inertia.body_j;
  double lambda = rolling_friction * std::abs(normal_force);
  if (response > 0.0) lambda = std::min(lambda, speed / (dt * response));
  const Vec3 axis = g.normal.cross(rolling_velocity) / speed;
  t.on_i = -lambda * g.radius_i * axis;
  t.on_j = lambda * lever_j * axis;
  return t;
}

}  // namespace demcheck::solver
