// The fixed pipeline of one contact point, run by System and ParticleSystem alike: normal ->
// cohesion -> Coulomb limit -> tangential (physics.md sec. 2-4), then the force on j and both torques.
// Rolling and spinning come after every contact force of the step (they need the bodies' loads).
#pragma once

#include <algorithm>
#include <cmath>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {

// Per-contact history, apart from the pair's parameters.
template <class T>
struct ContactStateOf {
  Vec3Of<T> tangential_displacement = lanes::zero<T>();  // delta_t
  T impact_speed = T(0.0);                               // v_o, approach speed when the contact began
};
using ContactState = ContactStateOf<double>;

// A contact that begins: Flores' v_o (physics.md eq. (22)). An impact keeps its own approach speed
// -v_n; a contact that begins slower than the rest speed v_r begins at rest (placed touching, or
// settling into contact), where (21) would be infinite, and takes v_c. Chrono's rule floors every
// contact at v_c (floored_at_vc), which damps an impact slower than v_c less than its own speed would.
template <class T>
ContactStateOf<T> new_contact_state(const ContactGeometryOf<T>& g, const Settings& settings) {
  ContactStateOf<T> state;
  const T approach = -g.normal_speed;
  const T v_c = T(settings.characteristic_velocity);
  state.impact_speed = settings.flores_impact_speed == FloresImpactSpeed::floored_at_vc
                           ? lanes::max(approach, v_c)
                           : lanes::select(approach < T(settings.flores_rest_speed), v_c, approach);
  return state;
}

// What the pipeline reads of a PairLaw, lane by lane (built once per pair law).
template <class T>
struct ContactCoefficientsOf {
  NormalParametersOf<T> normal;
  TangentialParametersOf<T> tangential;
  T friction = T(0.0);  // mu_s
  T cohesion = T(0.0);  // F_c, a constant of the pair (cohesion_models.h)
};
using ContactCoefficients = ContactCoefficientsOf<double>;

inline ContactCoefficients contact_coefficients(const PairLaw& pair) {
  return {pair.law.normal, pair.law.tangential, pair.coefficients.friction, pair.coefficients.cohesion_force};
}

template <class T>
struct ContactForcesOf {
  T normal_force = T(0.0);                            // F_n (elastic + dissipative), without cohesion
  T cohesion = T(0.0);                                // F_c, acting along -n on j
  TangentialForceOf<T> tangential;                    // F_t on j, the new delta_t, sliding
  Vec3Of<T> normal_force_on_j = lanes::zero<T>();     // (F_n - F_c) n
  Vec3Of<T> force_on_j = lanes::zero<T>();            // (F_n - F_c) n + F_t
  Vec3Of<T> torque_i = lanes::zero<T>();              // arm_i x (-force_on_j)
  Vec3Of<T> torque_j = lanes::zero<T>();              // arm_j x force_on_j
};
using ContactForces = ContactForcesOf<double>;

// The forces of a touching contact; `state` carries the new tangential displacement out.
template <class T>
ContactForcesOf<T> contact_forces(const ContactCoefficientsOf<T>& pair, const ContactGeometryOf<T>& g,
                                  ContactStateOf<T>& state, const Settings& settings) {
  ContactForcesOf<T> f;
  const OverlapRootsOf<T> overlap = overlap_roots(g.overlap);
  f.normal_force = normal_force(pair.normal, overlap, g.normal_speed, state.impact_speed, settings.no_tension).total();
  f.cohesion = pair.cohesion;
  // Coulomb limit mu_s |F_n| on the repulsive force, or mu_s |F_n - F_c| on the net one (physics.md
  // eqs. (33), (33a)).
  const T load = settings.coulomb_load == CoulombLoad::net ? T(f.normal_force - f.cohesion) : f.normal_force;
  const T coulomb_limit = pair.friction * lanes::abs(load);
  f.tangential = tangential_force(pair.tangential, g, overlap, state.tangential_displacement, coulomb_limit,
                                  settings.dt, settings.tangential, settings.coulomb_reset);
  state.tangential_displacement = f.tangential.displacement;
  f.normal_force_on_j = (f.normal_force - f.cohesion) * g.normal;
  f.force_on_j = f.normal_force_on_j + f.tangential.force;
  f.torque_i = lanes::cross(g.arm_i, Vec3Of<T>(-f.force_on_j));
  f.torque_j = lanes::cross(g.arm_j, f.force_on_j);
  return f;
}

inline ContactForces contact_forces(const PairLaw& pair, const ContactGeometry& g, ContactState& state,
                                    const Settings& settings) {
  return contact_forces(contact_coefficients(pair), g, state, settings);
}

}  // namespace demcheck::solver
