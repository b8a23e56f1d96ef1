// The fixed pipeline of one contact point, run by System and ParticleSystem alike: normal ->
// cohesion -> Coulomb limit -> tangential (SPEC 2-4), then the force on j and both torques.
// Rolling and spinning come after every contact force of the step (they need the bodies' loads).
#pragma once

#include <algorithm>
#include <cmath>

#include "demcheck/solver/cohesion.h"
#include "demcheck/solver/geometry.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {

// Per-contact history, apart from the pair's parameters.
struct ContactState {
  Vec3 tangential_displacement = Vec3::Zero();  // delta_t
  double impact_speed = 0.0;                    // v_o, approach speed when the contact began
};

// A contact that begins. Flores needs v_o > 0; a contact that starts at rest (tests 2, 5-7) takes
// v_o = v_c, as Chrono does (SPEC 9). Impacts faster than v_c keep their own speed.
inline ContactState new_contact_state(const ContactGeometry& g, const Settings& settings) {
  ContactState state;
  state.impact_speed = std::max(-g.normal_speed, settings.characteristic_velocity);
  return state;
}

struct ContactForces {
  double normal_force = 0.0;             // F_n (elastic + dissipative), without cohesion
  double cohesion = 0.0;                 // F_c, acting along -n on j
  TangentialForce tangential;            // F_t on j, the new delta_t, sliding
  Vec3 normal_force_on_j = Vec3::Zero();  // (F_n - F_c) n
  Vec3 force_on_j = Vec3::Zero();         // (F_n - F_c) n + F_t
  Vec3 torque_i = Vec3::Zero();           // arm_i x (-force_on_j)
  Vec3 torque_j = Vec3::Zero();           // arm_j x force_on_j
};

// The forces of a touching contact; `state` carries the new tangential displacement out.
inline ContactForces contact_forces(const PairLaw& pair, const ContactGeometry& g, ContactState& state,
                                    const Settings& settings) {
  ContactForces f;
  const OverlapRoots overlap = overlap_roots(g.overlap);
  f.normal_force = normal_force(pair.law.normal, overlap, g.normal_speed, state.impact_speed, settings.no_tension)
                       .total();
  f.cohesion = cohesion_force(pair.coefficients.cohesion, pair.properties.radius_eff);
  // Coulomb limit |F_t| <= mu_s |F_n + F_c| with F_c = -C n (P-eq chono_ftmax).
  const double coulomb_limit = pair.coefficients.friction * std::abs(f.normal_force - f.cohesion);
  f.tangential = tangential_force(pair.law.tangential, g, overlap, state.tangential_displacement, coulomb_limit,
                                  settings.dt, settings.tangential, settings.coulomb_reset);
  state.tangential_displacement = f.tangential.displacement;
  f.normal_force_on_j = (f.normal_force - f.cohesion) * g.normal;
  f.force_on_j = f.normal_force_on_j + f.tangential.force;
  f.torque_i = g.arm_i.cross(-f.force_on_j);
  f.torque_j = g.arm_j.cross(f.force_on_j);
  return f;
}

}  // namespace demcheck::solver
