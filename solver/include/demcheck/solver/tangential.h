// Tangential force with stored history and the Coulomb clip (SPEC section 3; paper P-eq
// chono_ftmax, chono_ftprime, chono_ft).
#pragma once

#include <cmath>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/normal.h"

namespace demcheck::solver {

struct TangentialParameters {
  double stiffness = 0.0;          // k_t
  double damping = 0.0;            // g_t
  double stiffness_exponent = 0.0; // s: the spring is k_t delta_n^s
  double damping_exponent = 0.0;   // q: the dashpot is g_t delta_n^q
};

// Hooke: k_t = k_n, g_t = g_n, s = q = 0.
inline TangentialParameters hooke_tangential(const NormalParameters& normal) {
  return {normal.stiffness, normal.damping, 0.0, 0.0};
}

// Hertz and Flores: k_t = 8 G* sqrt(R), g_t = -2 ln e / sqrt(ln^2 e + pi^2) sqrt(5/6) sqrt(M k_t),
// s = 1/2, q = 1/4 (Mindlin: k_t delta^(1/2) = 8 G* a with a = sqrt(R delta)).
inline TangentialParameters mindlin_tangential(double shear_eff, double radius_eff, double mass_eff,
                                               double restitution) {
  TangentialParameters p;
  p.stiffness = 8.0 * shear_eff * std::sqrt(radius_eff);
  p.damping = detail::hertz_damping_factor(restitution) * std::sqrt(mass_eff * p.stiffness);
  p.stiffness_exponent = 0.5;
  p.damping_exponent = 0.25;
  return p;
}

struct TangentialForce {
  Vec3 force = Vec3::Zero();         // on body j
  Vec3 displacement = Vec3::Zero();  // delta_t to store for the next step
  bool sliding = false;              // the Coulomb limit clipped the trial force
};

// Carries the stored delta_t into the current tangent plane keeping its length (the contact frame
// rotated since the last step; SPEC 3 "projected onto the current tangent plane").
inline Vec3 project_onto_tangent_plane(const Vec3& displacement, const Vec3& normal) {
  const Vec3 projected = displacement - displacement.dot(normal) * normal;
  const double projected_length = projected.norm();
  if (projected_length == 0.0) return Vec3::Zero();
  return projected * (displacement.norm() / projected_length);
}

// One step of the tangential law. multistep: delta_t <- project(delta_t) + v_t dt (the paper);
// onestep: delta_t <- v_t dt (Chrono's default, no memory). Trial force
// F_t' = -k_t delta_n^s delta_t - g_t delta_n^q v_t; if |F_t'| > coulomb_limit the force is scaled
// to the limit along F_t' and delta_t reset so that the spring alone (CoulombReset::spring) or
// spring plus dashpot (spring_and_dashpot) give that force (see types.h).
// `overlap` holds g.overlap and its roots (normal.h), shared with the normal law.
inline TangentialForce tangential_force(const TangentialParameters& p, const ContactGeometry& g,
                                        const OverlapRoots& overlap, const Vec3& stored_displacement,
                                        double coulomb_limit, double dt, TangentialMode mode,
                                        CoulombReset reset = CoulombReset::spring) {
  TangentialForce t;
  const Vec3 carried = mode == TangentialMode::multistep
                           ? project_onto_tangent_plane(stored_displacement, g.normal)
                           : Vec3::Zero();
  t.displacement = carried + g.tangential_velocity * dt;
  const double spring = p.stiffness * power(overlap, p.stiffness_exponent);
  const double dashpot = p.damping * power(overlap, p.damping_exponent);
  const Vec3 trial = -spring * t.displacement - dashpot * g.tangential_velocity;
  const double trial_magnitude = trial.norm();
  if (trial_magnitude > coulomb_limit) {
    t.force = trial * (coulomb_limit / trial_magnitude);
    const Vec3 spring_force =
        reset == CoulombReset::spring ? t.force : Vec3(t.force + dashpot * g.tangential_velocity);
    if (spring > 0.0) t.displacement = -spring_force / spring;
    t.sliding = true;
  } else {
    t.force = trial;
  }
  return t;
}

inline TangentialForce tangential_force(const TangentialParameters& p, const ContactGeometry& g,
                                        const Vec3& stored_displacement, double coulomb_limit, double dt,
                                        TangentialMode mode, CoulombReset reset = CoulombReset::spring) {
  return tangential_force(p, g, overlap_roots(g.overlap), stored_displacement, coulomb_limit, dt, mode, reset);
}

}  // namespace demcheck::solver
