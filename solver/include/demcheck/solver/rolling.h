// Rolling resistance (physics.md sec. 5.2, eqs. (47)-(50)).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "demcheck/solver/geometry.h"

namespace demcheck::solver {

// How strongly a torque about an axis changes each body's angular velocity: 1/I (0 if fixed).
template <class T>
struct InverseInertiaOf {
  T body_i = T(0.0);
  T body_j = T(0.0);
};
using InverseInertia = InverseInertiaOf<double>;

template <class T>
struct TorquePairOf {
  Vec3Of<T> on_i = lanes::zero<T>();
  Vec3Of<T> on_j = lanes::zero<T>();
};
using TorquePair = TorquePairOf<double>;

// The angular velocity a sphere reaches at the end of the step under `torque` (semi-implicit Euler,
// I dw/dt = T): w + dt I^-1 T; a body that does not respond to forces keeps w. The guards below
// take their angular velocities from here.
template <class T>
Vec3Of<T> predicted_angular_velocity(TruthOf<T> responds, const Vec3Of<T>& angular_velocity,
                                     std::type_identity_t<T> inverse_inertia, const Vec3Of<T>& torque, double dt) {
  return lanes::select(responds, Vec3Of<T>(angular_velocity + T(dt) * inverse_inertia * torque), angular_velocity);
}

// v_rot = r_i (w_i x n) - r_j (w_j x n). M_r = mu_r r |F_n| against the relative rolling:
// on i, -mu_r r_i |F_n| u; on j, +mu_r r_j |F_n| u, with u = n x v_rot / |v_rot| (physics.md eq. (49)).
// A plate (r_j infinite) takes no torque.
//
// No-reversal guard: the angular velocities passed in are those the bodies would reach at the end of
// this step under every other load (w + dt I^-1 T_other). The rolling torque changes v_rot by
// -dt lambda (r_i^2/I_i + r_j^2/I_j) along v_rot/|v_rot| (lambda = mu_r |F_n|); if that would
// overshoot zero, lambda is reduced so that the relative rolling ends the step exactly at rest.
// Near rest the torque therefore acts as static rolling resistance (up to mu_r r |F_n|) instead of
// switching off below a threshold speed, which would let the stored tangential spring roll the
// sphere back.
// The magnitude lambda = mu_r |F_n| (or less, by the guard) and the axis u of the rolling torques,
// both zero where no torque acts: the torques are -lambda r_i u on i and +lambda r_j u on j
// (rolling_torque). The many-body path stores these four numbers a contact instead of six.
template <class T>
struct RollingResistanceOf {
  T lambda = T(0.0);
  Vec3Of<T> axis = lanes::zero<T>();
};
using RollingResistance = RollingResistanceOf<double>;

template <class T>
RollingResistanceOf<T> rolling_resistance(const ContactGeometryOf<T>& g, const Vec3Of<T>& predicted_angular_velocity_i,
                                          const Vec3Of<T>& predicted_angular_velocity_j,
                                          std::type_identity_t<T> rolling_friction, std::type_identity_t<T> normal_force,
                                          const InverseInertiaOf<T>& inverse_inertia, double dt) {
  const T lever_j = g.j_is_plate ? T(0.0) : g.radius_j;
  const Vec3Of<T> rolling_velocity = g.radius_i * lanes::cross(predicted_angular_velocity_i, g.normal) -
                                     lever_j * lanes::cross(predicted_angular_velocity_j, g.normal);
  const T speed = lanes::norm(rolling_velocity);
  const T response =
      g.radius_i * g.radius_i * inverse_inertia.body_i + lever_j * lever_j * inverse_inertia.body_j;
  const T lambda_limit = rolling_friction * lanes::abs(normal_force);
  const T lambda = lanes::select(response > T(0.0), lanes::min(lambda_limit, T(speed / (T(dt) * response))),
                                 lambda_limit);
  const Vec3Of<T> axis = lanes::cross(g.normal, rolling_velocity) * (T(1.0) / speed);
  // no torque without a coefficient, a normal force or a relative rolling
  const TruthOf<T> acts = (rolling_friction > T(0.0)) & (normal_force != T(0.0)) & (speed != T(0.0));
  return {lanes::select(acts, lambda, T(0.0)), lanes::select(acts, axis, lanes::zero<T>())};
}

// The torques of a rolling resistance: -lambda r_i u on i, +lambda r_j u on j (+0 where none acts).
template <class T>
TorquePairOf<T> rolling_torques(const ContactGeometryOf<T>& g, const RollingResistanceOf<T>& r) {
  const T lever_j = g.j_is_plate ? T(0.0) : g.radius_j;
  const TruthOf<T> acts = r.lambda != T(0.0);
  TorquePairOf<T> t;
  t.on_i = lanes::select(acts, Vec3Of<T>(-r.lambda * g.radius_i * r.axis), lanes::zero<T>());
  t.on_j = lanes::select(acts, Vec3Of<T>(r.lambda * lever_j * r.axis), lanes::zero<T>());
  return t;
}

template <class T>
TorquePairOf<T> rolling_torque(const ContactGeometryOf<T>& g, const Vec3Of<T>& predicted_angular_velocity_i,
                               const Vec3Of<T>& predicted_angular_velocity_j, std::type_identity_t<T> rolling_friction,
                               std::type_identity_t<T> normal_force, const InverseInertiaOf<T>& inverse_inertia,
                               double dt) {
  return rolling_torques(g, rolling_resistance(g, predicted_angular_velocity_i, predicted_angular_velocity_j,
                                               rolling_friction, normal_force, inverse_inertia, dt));
}

}  // namespace demcheck::solver
