// Many bodies: spheres and plates, with a neighbour list (neighbor.h) and a parallel force loop.
// The contact physics is System's, function for function (pair_law.h, normal.h, tangential.h,
// cohesion.h, rolling.h, spinning.h); what differs is how contacts are found and summed:
// - candidates from a cell grid with a skin, rebuilt once a body has moved skin/2;
// - per-contact history in the candidate's slot, carried over a rebuild by body pair;
// - every pass writes only its own slot or body, and each body sums its contacts in the order of
//   System (by (body_i, body_j)), so the result does not depend on the thread count and a two-body
//   case gives System's numbers bit for bit;
// - rolling and spinning resistance: each contact's no-reversal guard (rolling.h) is taken against
//   the angular velocity under every contact force and torque, not under the resistance of the
//   body's other contacts as System's sequential pass does. For a body with one resisting contact
//   (every two-body test) the two are the same.
// Spheres' orientations are not integrated (a sphere's contact geometry does not depend on it).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "demcheck/solver/neighbor.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/rolling.h"
#include "demcheck/solver/system.h"

namespace demcheck::solver {

struct ParticleOptions {
  int threads = 1;
  double skin = 0.0;  // [m] of the neighbour list; 0 = 0.1 x the smallest sphere diameter
};

class ParticleSystem {
 public:
  // Throws std::invalid_argument for a box (the many-body path has spheres and plates only).
  ParticleSystem(std::vector<Body> bodies, Settings settings, ParticleOptions options = {});

  void step() {
    compute_forces();
    integrate();
  }
  void compute_forces();
  void integrate();
  void launch(int body, const Vec3& velocity, const Vec3& angular_velocity) {
    velocity_[body] = velocity;
    angular_velocity_[body] = angular_velocity;
  }

  double time() const { return time_; }
  std::size_t size() const { return specs_.size(); }
  const Vec3& position(int k) const { return position_[k]; }
  const Vec3& velocity(int k) const { return velocity_[k]; }
  const Vec3& angular_velocity(int k) const { return angular_velocity_[k]; }
  const std::vector<BodyLoad>& loads() const { return loads_; }
  // The contacts of the last force evaluation, ordered by (body_i, body_j) as System's.
  std::vector<ContactRecord> contacts() const;
  std::size_t sphere_contacts() const;  // touching sphere pairs
  // Translational plus rotational energy of the free bodies [J], summed in a fixed order.
  double kinetic_energy() const;
  long rebuilds() const { return rebuilds_; }
  // The shortest contact duration of any two bodies that can touch (System's, per pair of body
  // classes: no n x n table).
  double shortest_contact_time() const;
  std::size_t candidates() const { return slots_.size(); }
  double skin() const { return skin_; }

 private:
  // One candidate contact. What the per-body sums read (force and torques) is kept apart in
  // SlotLoad, so that the gathers touch 80 bytes a contact instead of the whole slot.
  struct Slot {
    PairKey key;
    int law = 0;
    bool touching = false;
    bool sliding = false;
    ContactState state;
    Vec3 normal = Vec3::Zero();
    double overlap = 0.0;
    double normal_force = 0.0;  // F_n without cohesion
    double cohesion = 0.0;      // F_c, acting along -n on j
    Vec3 tangential_force = Vec3::Zero();
    TorquePair rolling, spinning;
  };
  struct SlotLoad {
    Vec3 force_on_j = Vec3::Zero();
    Vec3 torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
    bool touching = false;
  };

  void rebuild();
  bool needs_rebuild() const;
  void contact_pass();
  void resistance_pass();

  std::vector<Body> specs_;  // as given: shape, motion, material, size; the state is in the arrays
  Settings settings_;
  int threads_ = 1;
  double skin_ = 0.0;
  std::vector<Vec3> position_, velocity_, angular_velocity_, plate_normal_;
  std::vector<double> radius_, mass_, inertia_, inverse_inertia_;
  std::vector<char> free_, plate_;
  std::vector<int> spheres_, plates_;
  std::vector<Vec3> built_at_;  // positions at the last rebuild
  std::vector<PairLaw> laws_;
  std::vector<int> class_of_;                           // bodies equal in all a law depends on share a class
  std::map<std::pair<int, int>, int> law_of_classes_;   // (class i, class j) -> laws_ index
  std::vector<Slot> slots_;               // sorted by key
  std::vector<SlotLoad> slot_loads_;      // slots_[k]'s loads
  std::vector<int> body_start_, body_slots_;  // per body, its slots in key order (slot * 2 + side)
  std::vector<BodyLoad> loads_;
  long steps_ = 0, rebuilds_ = 0;
  double time_ = 0.0;
};

}  // namespace demcheck::solver
