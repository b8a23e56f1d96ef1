// The fixed data of one body pair, built once from the two bodies: mixed coefficients, effective
// values and the contact law. Both the two-body System and the many-body ParticleSystem build it
// here, so a pair has the same law whichever path runs it. The sub-model registries
// (normal_models.h and the rest, sub_model.h) are read here, at setup, and nowhere in the force path.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/material.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {

struct Body {
  std::string name;
  Shape shape = Shape::sphere;
  Motion motion = Motion::free;
  Material material;
  double radius = 0.0;             // sphere [m]
  double mass = 0.0;               // sphere, box [kg]
  Vec3 half_extents = Vec3::Zero();  // box [m]
  double corner_radius = 0.1;      // box: curvature radius of each corner contact [m]
  Vec3 position = Vec3::Zero();    // centre; for a plate a point on it
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 plate_normal = Vec3::UnitZ();  // plate: unit outward normal
  bool lock_rotation = false;         // translates only: torques do not turn it (System only)
};

struct Settings {
  NormalModel model = NormalModel::hooke;
  TangentialMode tangential = TangentialMode::multistep;
  CoulombReset coulomb_reset = CoulombReset::spring;
  bool no_tension = false;
  CoulombLoad coulomb_load = CoulombLoad::repulsive;  // physics.md eq. (33)
  FloresImpactSpeed flores_impact_speed = FloresImpactSpeed::approach;  // physics.md eq. (22)
  double flores_rest_speed = 0.01;       // [m/s] slower contacts begin at rest (eq. (22))
  double characteristic_velocity = 1.0;  // v_c [m/s]
  double dt = 1e-5;                      // [s]
  Vec3 gravity = Vec3::Zero();
  double gravity_start = 0.0;            // [s]
};

// The normal and tangential parameters of a pair: its normal model's spring, dashpot and tangential law.
struct ContactLaw {
  NormalParameters normal;
  TangentialParameters tangential;
};

struct PairLaw {
  bool can_touch = false;
  PairCoefficients coefficients;
  PairProperties properties;
  ContactLaw law;
};

// A fixed, prescribed or plate body does not respond to forces.
inline bool moves_freely(const Body& b) { return b.motion == Motion::free && b.shape != Shape::plate; }

// A solid sphere's inertia is isotropic, I = 2/5 m r^2, so Euler's equations reduce to I dw/dt = T
// (w x I w = 0): the angular velocity gains dt T / I in a semi-implicit Euler step.
inline Vec3 sphere_spin_increment(const Vec3& torque, double inertia, double dt) { return dt * torque / inertia; }

// The contact law of `model` for a pair (normal_models.h, damping_models.h, tangential_models.h).
ContactLaw build_contact_law(NormalModel model, const PairProperties& pair);

// The mixed coefficients of two materials, each by its sub-model's mixing (physics.md sec. 1.4), and
// the pair's cohesion at its R (physics.md sec. 4.3).
PairCoefficients mix(const Material& a, const Material& b, double radius_eff);

// The law of body i against body j (j a plate, or both spheres; a box only against a plate).
// Throws std::invalid_argument for a box against a sphere or a box, and for a sub-model that acts
// beyond contact (contacts are found where bodies overlap).
PairLaw make_pair_law(const Body& i, const Body& j, const Settings& settings);

// The shortest contact duration of a pair that can touch, for the time-step check (physics.md sec. 6.3):
// Hooke the undamped t_c = pi sqrt(M/k_n); Hertz and Flores the elastic Hertz time
// 2.8682657 (M^2/(R E*^2 v))^(1/5) at v = max(impact_speed, v_c).
double contact_time(const PairLaw& pair, NormalModel model, double impact_speed);

}  // namespace demcheck::solver
