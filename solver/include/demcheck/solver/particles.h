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
// - the contact and resistance passes compute W slots at a time (pair_pass.h: the same force-law
//   templates on Pack<W>, lanes.h), and every width gives the bits of one slot at a time; so does
//   the integration, W bodies at a time;
// - a force evaluation, and a batch of advance(n), is one OpenMP region whose passes are team loops
//   (parallel.h) split by each thread's measured speed (team_split.h): one fork a batch, a barrier
//   between passes.
// Spheres' orientations are not integrated (a sphere's contact geometry does not depend on it).
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "demcheck/solver/neighbor.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/rolling.h"
#include "demcheck/solver/system.h"
#include "demcheck/solver/team_split.h"

namespace demcheck::solver {

struct ParticleOptions {
  int threads = 1;
  double skin = 0.0;  // [m] of the neighbour list; 0 = 0.1 x the smallest sphere diameter
  // Sphere pairs computed this many at once (lanes.h): 0 = the widest this CPU runs (8 with
  // AVX-512, 4 with AVX2, else 2); 1 = one at a time. Every width gives the same bits.
  int lanes = 0;
};

// The pair widths this CPU can run, widest first (8, 4, 2, 1 as available).
std::vector<int> available_lanes();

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
  // `steps` times integrate() then compute_forces() (the same bits), in one parallel region until a
  // rebuild falls between them.
  void advance(long steps = 1);
  void launch(int body, const Vec3& velocity, const Vec3& angular_velocity) {
    velocity_[body] = velocity;
    angular_velocity_[body] = angular_velocity;
    if (packs_motion()) pack_motion(body);
  }

  double time() const { return time_; }
  std::size_t size() const { return specs_.size(); }
  const Vec3& position(int k) const { return position_[k]; }
  const Vec3& velocity(int k) const { return velocity_[k]; }
  const Vec3& angular_velocity(int k) const { return angular_velocity_[k]; }
  BodyLoad body_load(int k) const { return {force_[k], torque_[k]}; }
  std::vector<BodyLoad> loads() const;
  // The contacts of the last force evaluation, ordered by (body_i, body_j) as System's.
  // Throws std::logic_error without contact details (keep_contact_details).
  std::vector<ContactRecord> contacts() const;
  // Whether each force evaluation keeps what only contacts() reads (tangential force, sliding,
  // overlap): on by default; off saves 40 bytes of stores a contact a step (the benchmark).
  void keep_contact_details(bool keep) { details_ = keep; }
  std::size_t sphere_contacts() const;  // touching sphere pairs
  // Translational plus rotational energy of the free bodies [J], summed in a fixed order.
  double kinetic_energy() const;
  long rebuilds() const { return rebuilds_; }
  // The shortest contact duration of any two bodies that can touch (System's, per pair of body
  // classes: no n x n table).
  double shortest_contact_time(double impact_speed) const;
  std::size_t candidates() const { return slots_.size(); }
  int lanes() const { return lanes_; }
  double skin() const { return skin_; }

 private:
  // The candidate contacts, a field an array (structure of arrays: the pair pass reads and writes a
  // field of W neighbouring slots with one instruction). The sphere pairs come first, in key order,
  // then the sphere-plate slots, in key order; key_order_ lists every slot in key order.
  struct Slots {
    std::vector<int> body_i, body_j;  // the key's two bodies, a field each for the lanes' gathers
    std::vector<int> law;
    std::vector<std::int64_t> touching;  // -1 (every bit) while touching, else 0: a lane mask
    std::vector<double> displacement[3];  // delta_t, the history (contact.h ContactState)
    std::vector<double> impact_speed;     // v_o
    std::vector<double> normal[3];
    std::vector<double> overlap;
    std::vector<double> normal_force;  // F_n without cohesion
    std::vector<double> tangential_force[3];
    std::vector<std::int64_t> sliding;  // -1 or 0, as touching
    // the contact's loads on the bodies, and its rolling and spinning torques; 0 where the slot
    // does not touch (the per-body sums add every slot: particles_step.cpp force_sums). Rolling is
    // lambda and u (rolling.h RollingResistance: -lambda r_i u on i, +lambda r_j u on j), spinning
    // the torque on i (-that on j, spinning.h).
    std::vector<double> force_on_j[3], torque_i[3], torque_j[3];
    std::vector<double> rolling_lambda, rolling_axis[3], spinning[3];
    PairKey key(std::size_t k) const { return {body_i[k], body_j[k]}; }
    std::size_t size() const { return body_i.size(); }
    void resize(std::size_t n);
  };
  // What a pair law's two bodies bring to the pair passes (each law is one pair of body classes, so
  // these are the law's): broadcast when every lane has one law.
  struct LawBodies {
    double radius_i = 0.0, radius_j = 0.0;
    double inverse_inertia_i = 0.0, inverse_inertia_j = 0.0;
    std::int64_t free_i = 0, free_j = 0;  // lane masks
  };

  void rebuild();
  // whether a body has moved more than half the skin since the last rebuild (its largest |x - x_0|^2)
  bool rebuild_due(double largest_move_squared) const;
  void tick();  // the step count and the time, one step on
  bool packs_motion() const { return lanes_ == 8; }  // only the 8-lane pass reads motion_
  void pack_motion(long body);                       // motion_'s copy of the body's state
  void contact_pass();
  void force_sums();
  void resistance_pass();
  void torque_sums();
  void contact_slot(long k);     // one slot, one lane
  void resistance_slot(long k);  // one slot, one lane
  // Chunks [first, last) of W contacts of the sphere pairs (slots 0 .. pair_count_) or of the
  // sphere-plate contacts (the rest) (pair_pass.h, one instantiation per instruction set).
  template <int W, bool plates>
  void pair_contacts(long first, long last);
  template <int W, bool plates>
  void pair_resistance(long first, long last);
  // Semi-implicit Euler of bodies [W block, W block + W): their 3 W components, W at a time.
  template <int W>
  void integrate_lanes(long block);
  void integrate_body(long k);
  long integrate_blocks() const;
  double integrate_block(long block);  // integrates; returns the largest squared move of its bodies
  void force_passes();                 // team loops, inside one region
  long team_items() const;             // what the region's team is sized for
  template <class T>
  ContactCoefficientsOf<T> lane_coefficients(long base, int lanes, bool one_law) const;
  bool one_law(long base, int lanes) const;
  // value(law) of each lane's law: broadcast when the lanes have one law
  template <class T, class Value>
  T lane_values(long base, int lanes, bool one_law, Value value) const;
  template <class T>
  BodyKinematicsOf<T> kinematics(const int* body) const;
  template <class Run>
  void over_lanes(Run&& run, TeamSplit& pair_split, TeamSplit& plate_split);

  std::vector<Body> specs_;  // as given: shape, motion, material, size; the state is in the arrays
  Settings settings_;
  int threads_ = 1;
  int lanes_ = 1;
  double skin_ = 0.0;
  std::vector<Vec3> position_, velocity_, angular_velocity_, plate_normal_;
  // x, v and the first two components of w of each body, 8 doubles a body: the 8-lane pair pass
  // loads 8 bodies' blocks and transposes them (lanes.h) instead of gathering 8 components
  std::vector<double> motion_;
  std::vector<double> radius_, mass_, inertia_, inverse_inertia_;
  std::vector<double> rolling_lever_;  // r of a sphere, 0 for a plate (rolling.h lever_j)
  std::vector<char> free_, plate_;
  std::vector<char> moves_;  // free or prescribed: integrated
  std::vector<std::int64_t> free_lanes_;  // free_ as lane masks (-1 or 0) for the pair passes' gathers
  // per component of a body's vectors (3 a body, as Vec3 lays them out), for the W-lane integrate:
  // m, I, and free_ and moves_ as lane masks
  std::vector<double> component_mass_, component_inertia_;
  std::vector<std::int64_t> component_free_, component_moves_;
  std::vector<int> spheres_, plates_;
  std::vector<Vec3> built_at_;  // positions at the last rebuild
  double largest_move_squared_ = 0.0;  // the largest |x - built_at_|^2 [m^2] (integrate finds it)
  std::vector<PairLaw> laws_;
  std::vector<ContactCoefficients> coefficients_;  // laws_[k]'s, as the contact pipeline reads them
  std::vector<LawBodies> law_bodies_;              // laws_[k]'s bodies
  bool details_ = true;
  bool rolls_ = false, spins_ = false;  // some law has rolling, spinning friction (else those fields stay +0)
  // every sphere-pair law has r_i = r_j: then a pair slot's torque on j, (-r n) x F, is its torque
  // on i, (r n) x (-F), to the bit (a negation is exact, so (-a) b = a (-b)), and is not stored
  bool equal_arms_ = true;
  std::vector<int> class_of_;                           // bodies equal in all a law depends on share a class
  std::map<std::pair<int, int>, int> law_of_classes_;   // (class i, class j) -> laws_ index
  Slots slots_;
  long pair_count_ = 0;              // slots [0, pair_count_) are sphere pairs
  std::vector<int> key_order_;       // every slot, in key order
  // per body k, its slots in key order: those it is j of in body_slots_[body_start_[k],
  // body_split_[k]), then those it is i of, up to body_start_[k + 1]
  std::vector<int> body_start_, body_split_, body_slots_;
  std::vector<Vec3> force_, torque_;  // each body's load of the last force evaluation
  // each team loop's split of its items among the threads (team_split.h: measured, not equal)
  struct TeamSplits {
    TeamSplit contacts, plate_contacts, forces, resistance, plate_resistance, torques, integration;
  } splits_;
  std::vector<Vec3> predicted_spin_;  // each body's angular velocity at the step's end under it (rolling.h)
  long steps_ = 0, rebuilds_ = 0;
  double time_ = 0.0;
};

}  // namespace demcheck::solver
