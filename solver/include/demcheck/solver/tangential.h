// Tangential force with stored history and the Coulomb clip (physics.md sec. 3). Which spring and
// dashpot a normal model has: tangential_models.h.
#pragma once

#include <cmath>
#include <type_traits>

#include "demcheck/solver/damping.h"
#include "demcheck/solver/geometry.h"
#include "demcheck/solver/normal.h"

namespace demcheck::solver {

template <class T>
struct TangentialParametersOf {
  T stiffness = T(0.0);            // k_t
  T damping = T(0.0);              // g_t
  double stiffness_exponent = 0.0; // s: the spring is k_t delta_n^s (the model's, in every lane)
  double damping_exponent = 0.0;   // q: the dashpot is g_t delta_n^q
};
using TangentialParameters = TangentialParametersOf<double>;

// Hooke (physics.md eq. (28)): k_t = k_n, g_t = g_n, s = q = 0.
inline TangentialParameters hooke_tangential(const NormalParameters& normal) {
  return {normal.stiffness, normal.damping, 0.0, 0.0};
}

// Hertz and Flores (physics.md eqs. (29), (30)): k_t = 8 G* sqrt(R), g_t = h(e) sqrt(M k_t),
// s = 1/2, q = 1/4 (Mindlin: k_t delta^(1/2) = 8 G* a with a = sqrt(R delta)).
inline TangentialParameters mindlin_tangential(double shear_eff, double radius_eff, double mass_eff,
                                               double restitution) {
  TangentialParameters p;
  p.stiffness = 8.0 * shear_eff * std::sqrt(radius_eff);
  p.damping = hertz_damping_factor(restitution) * std::sqrt(mass_eff * p.stiffness);
  p.stiffness_exponent = 0.5;
  p.damping_exponent = 0.25;
  return p;
}

template <class T>
struct TangentialForceOf {
  Vec3Of<T> force = lanes::zero<T>();         // on body j
  Vec3Of<T> displacement = lanes::zero<T>();  // delta_t to store for the next step
  TruthOf<T> sliding = false;                 // the Coulomb limit clipped the trial force
};
using TangentialForce = TangentialForceOf<double>;

// Carries the stored delta_t into the current tangent plane keeping its length (the contact frame
// rotated since the last step; physics.md eq. (31)).
template <class T>
Vec3Of<T> project_onto_tangent_plane(const Vec3Of<T>& displacement, const Vec3Of<T>& normal) {
  const Vec3Of<T> projected = displacement - lanes::dot(displacement, normal) * normal;
  const T projected_squared = lanes::dot(projected, projected);
  // |delta_t| / |projected| with one square root
  const Vec3Of<T> rescaled = projected * lanes::sqrt(lanes::dot(displacement, displacement) / projected_squared);
  return lanes::select(projected_squared == T(0.0), lanes::zero<T>(), rescaled);
}
inline Vec3 project_onto_tangent_plane(const Vec3& displacement, const Vec3& normal) {
  return project_onto_tangent_plane<double>(displacement, normal);
}

// One step of the tangential law. multistep: delta_t <- project(delta_t) + v_t dt (the paper);
// onestep: delta_t <- v_t dt (Chrono's default, no memory). Trial force
// F_t' = -k_t delta_n^s delta_t - g_t delta_n^q v_t; if |F_t'| > coulomb_limit the force is scaled
// to the limit along F_t' and delta_t reset so that the spring alone (CoulombReset::spring) or
// spring plus dashpot (spring_and_dashpot) give that force (see types.h).
// `overlap` holds g.overlap and its roots (normal.h), shared with the normal law.
template <class T>
TangentialForceOf<T> tangential_force(const TangentialParametersOf<T>& p, const ContactGeometryOf<T>& g,
                                      const OverlapRootsOf<T>& overlap, const Vec3Of<T>& stored_displacement,
                                      std::type_identity_t<T> coulomb_limit, double dt, TangentialMode mode,
                                      CoulombReset reset = CoulombReset::spring) {
  TangentialForceOf<T> t;
  const Vec3Of<T> carried = mode == TangentialMode::multistep
                                ? project_onto_tangent_plane<T>(stored_displacement, g.normal)
                                : lanes::zero<T>();
  t.displacement = carried + g.tangential_velocity * T(dt);
  const T spring = p.stiffness * power(overlap, p.stiffness_exponent);
  const T dashpot = p.damping * power(overlap, p.damping_exponent);
  const Vec3Of<T> trial = -spring * t.displacement - dashpot * g.tangential_velocity;
  const T trial_magnitude = lanes::norm(trial);
  const TruthOf<T> clipped = trial_magnitude > coulomb_limit;
  t.force = lanes::select(clipped, Vec3Of<T>(trial * (coulomb_limit / trial_magnitude)), trial);
  const Vec3Of<T> spring_force =
      reset == CoulombReset::spring ? t.force : Vec3Of<T>(t.force + dashpot * g.tangential_velocity);
  t.displacement = lanes::select(clipped & (spring > T(0.0)), Vec3Of<T>(spring_force * (T(-1.0) / spring)), t.displacement);
  t.sliding = clipped;
  return t;
}

inline TangentialForce tangential_force(const TangentialParameters& p, const ContactGeometry& g,
                                        const Vec3& stored_displacement, double coulomb_limit, double dt,
                                        TangentialMode mode, CoulombReset reset = CoulombReset::spring) {
  return tangential_force(p, g, overlap_roots(g.overlap), stored_displacement, coulomb_limit, dt, mode, reset);
}

}  // namespace demcheck::solver
