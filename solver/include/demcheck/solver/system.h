// Bodies, contacts and the time step. The solver's whole state; it knows nothing of scenario files.
#pragma once

#include <Eigen/Geometry>
#include <compare>
#include <map>
#include <string>
#include <vector>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/material.h"
#include "demcheck/solver/contact.h"
#include "demcheck/solver/pair_law.h"

namespace demcheck::solver {

// A contact point: body pair (i < j unless j is a plate, which is always j) and point index.
struct ContactKey {
  int body_i = 0;
  int body_j = 0;
  int point = 0;
  auto operator<=>(const ContactKey&) const = default;
};

// What one contact point did in the last force evaluation.
struct ContactRecord {
  ContactKey key;
  Vec3 normal = Vec3::Zero();
  double overlap = 0.0;
  Vec3 normal_force = Vec3::Zero();      // on j, including cohesion
  Vec3 cohesion_force = Vec3::Zero();    // on j
  Vec3 tangential_force = Vec3::Zero();  // on j
  Vec3 rolling_torque = Vec3::Zero();    // on i
  Vec3 spinning_torque = Vec3::Zero();   // on i
  bool sliding = false;
};

struct BodyLoad {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

class System {
 public:
  // Throws std::invalid_argument for a body pairing the solver does not support (box-sphere).
  System(std::vector<Body> bodies, Settings settings);

  // One step of dt: forces at the current state, then semi-implicit Euler (see system.cpp).
  void step() {
    compute_forces();
    integrate();
  }
  // The two stages of a step, separately, so that a caller can record the state together with the
  // forces evaluated on it.
  void compute_forces();
  void integrate();
  // The second stage of a step, then the first of the next (as ParticleSystem::advance).
  void advance() {
    integrate();
    compute_forces();
  }

  // Gives a body a new velocity and angular velocity (a launch after settling).
  void launch(int body, const Vec3& velocity, const Vec3& angular_velocity) {
    bodies_[body].velocity = velocity;
    bodies_[body].angular_velocity = angular_velocity;
  }

  double time() const { return time_; }
  const Settings& settings() const { return settings_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<BodyLoad>& loads() const { return loads_; }
  const std::vector<ContactRecord>& contacts() const { return contacts_; }
  const PairLaw& pair_law(int i, int j) const { return pair_laws_[pair_index(i, j)]; }
  // Sum over free bodies of 1/2 m v^2 + 1/2 w . (I w), I the principal inertia (body frame for a box).
  double kinetic_energy() const;

  // The shortest contact duration of any body pair (physics.md sec. 6.3, contact_time of pair_law.h),
  // at `impact_speed`, the fastest approach the caller expects (v_c is the floor).
  double shortest_contact_time(double impact_speed) const;

 private:
  std::size_t pair_index(int i, int j) const { return static_cast<std::size_t>(i) * bodies_.size() + j; }
  void add_contact(const ContactKey& key, const ContactGeometry& geometry, const PairLaw& pair,
                   std::map<ContactKey, ContactState>& next_states);
  double inverse_inertia_scalar(int body) const;
  Vec3 predicted_angular_velocity(int body) const;
  void add_resistance();

  // A sphere contact waiting for its rolling and spinning torques.
  struct ResistedContact {
    std::size_t record;            // index into contacts_
    ContactGeometry geometry;
    double normal_force;           // F_n without cohesion (physics.md eq. (13))
  };

  std::vector<Body> bodies_;
  Settings settings_;
  std::vector<PairLaw> pair_laws_;  // n x n, symmetric use through (i, j) of a ContactKey
  std::map<ContactKey, ContactState> states_;
  std::vector<ContactRecord> contacts_;
  std::vector<ResistedContact> resisted_;
  std::vector<BodyLoad> loads_;
  long steps_ = 0;
  double time_ = 0.0;
};

// Moment of inertia about the centre, principal axes in the body frame: sphere 2/5 m r^2 (solid),
// box m (b^2 + c^2)/3 with half extents (a, b, c). Plates and fixed bodies are never integrated.
Vec3 principal_inertia(const Body& body);

// The box's corner k (0..7) in world coordinates.
Vec3 box_corner(const Body& box, int k);

}  // namespace demcheck::solver
