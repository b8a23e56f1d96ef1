#include "demcheck/solver/particles.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "demcheck/solver/rolling.h"
#include "demcheck/solver/spinning.h"
#include "parallel.h"

namespace demcheck::solver {

namespace {

constexpr double kDefaultSkinPerDiameter = 0.1;
constexpr std::size_t kEnergyBlock = 1024;  // bodies per partial sum of the kinetic energy

// What a body's pair laws depend on: two bodies equal in all of it share every law.
auto law_class(const Body& b) {
  const Material& m = b.material;
  const Cohesion& c = m.cohesion;
  return std::make_tuple(static_cast<int>(b.shape), moves_freely(b), b.radius, b.mass, b.corner_radius, m.young,
                         m.poisson, m.restitution, m.friction, m.rolling_friction, m.spinning_friction,
                         static_cast<int>(c.model), c.constant_force, c.dmt_coefficient, c.hamaker, c.cleanliness,
                         c.separation);
}

}  // namespace

ParticleSystem::ParticleSystem(std::vector<Body> bodies, Settings settings, ParticleOptions options)
    : specs_(std::move(bodies)), settings_(settings), threads_(std::max(1, options.threads)) {
  const std::size_t n = specs_.size();
  position_.resize(n);
  velocity_.resize(n);
  angular_velocity_.resize(n);
  plate_normal_.resize(n, Vec3::UnitZ());
  radius_.resize(n, 0.0);
  mass_.resize(n, 0.0);
  inertia_.resize(n, 0.0);
  inverse_inertia_.resize(n, 0.0);
  free_.resize(n, 0);
  plate_.resize(n, 0);
  loads_.resize(n);
  double smallest = kInfinity;
  for (std::size_t k = 0; k < n; ++k) {
    Body& b = specs_[k];
    if (b.shape == Shape::box)
      throw std::invalid_argument("solver: the many-body path has spheres and plates only, not box '" + b.name + "'");
    if (b.shape == Shape::plate) b.plate_normal.normalize();
    position_[k] = b.position;
    velocity_[k] = b.velocity;
    angular_velocity_[k] = b.angular_velocity;
    plate_normal_[k] = b.plate_normal;
    radius_[k] = b.radius;
    mass_[k] = b.mass;
    free_[k] = moves_freely(b);
    plate_[k] = b.shape == Shape::plate;
    if (plate_[k]) {
      plates_.push_back(static_cast<int>(k));
    } else {
      spheres_.push_back(static_cast<int>(k));
      inertia_[k] = principal_inertia(b).x();
      // as System::inverse_inertia_scalar
      inverse_inertia_[k] = free_[k] ? 1.0 / principal_inertia(b).minCoeff() : 0.0;
      smallest = std::min(smallest, b.radius);
    }
  }
  std::map<decltype(law_class(specs_[0])), int> classes;
  class_of_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    class_of_[k] = classes.emplace(law_class(specs_[k]), static_cast<int>(classes.size())).first->second;
  skin_ = options.skin > 0.0 ? options.skin : (std::isfinite(smallest) ? kDefaultSkinPerDiameter * 2.0 * smallest : 0.0);
  rebuild();
}

double ParticleSystem::shortest_contact_time() const {
  // one body per class, and how many the class has (two bodies of one class can touch each other)
  std::vector<int> representative, members;
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const std::size_t c = static_cast<std::size_t>(class_of_[k]);
    if (c >= representative.size()) {
      representative.resize(c + 1, -1);
      members.resize(c + 1, 0);
    }
    if (representative[c] < 0) representative[c] = static_cast<int>(k);
    ++members[c];
  }
  double shortest = kInfinity;
  for (std::size_t a = 0; a < representative.size(); ++a)
    for (std::size_t b = 0; b < representative.size(); ++b) {
      if (a == b && members[a] < 2) continue;
      const PairLaw pair = make_pair_law(specs_[representative[a]], specs_[representative[b]], settings_);
      if (pair.can_touch) shortest = std::min(shortest, contact_time(pair, settings_.model));
    }
  return shortest;
}

bool ParticleSystem::needs_rebuild() const {
  const double largest = detail::parallel_max(static_cast<long>(specs_.size()), threads_, [&](long k) {
    return (position_[k] - built_at_[k]).squaredNorm();
  });
  return std::sqrt(largest) > 0.5 * skin_;
}

void ParticleSystem::rebuild() {
  // Candidates: sphere pairs within the skin, and each sphere against each plate it is within the
  // skin of. Sorted by key, which is System's order of contacts.
  std::vector<PairKey> keys = sphere_pairs_within({&spheres_, &position_, &radius_}, skin_, threads_);
  for (int s : spheres_)
    for (int p : plates_)
      if (radius_[s] - (position_[s] - position_[p]).dot(plate_normal_[p]) > -skin_) keys.push_back({s, p});
  std::sort(keys.begin(), keys.end());

  // Laws by class of the two bodies (built once per pair of classes), history by body pair.
  std::vector<Slot> next(keys.size());
  std::size_t old = 0;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    Slot& s = next[k];
    s.key = keys[k];
    while (old < slots_.size() && slots_[old].key < s.key) ++old;
    if (old < slots_.size() && slots_[old].key == s.key) {
      s = slots_[old];  // history, law and last forces
      continue;
    }
    const auto pair_class = std::make_pair(class_of_[s.key.i], class_of_[s.key.j]);
    auto found = law_of_classes_.find(pair_class);
    if (found == law_of_classes_.end()) {
      laws_.push_back(make_pair_law(specs_[s.key.i], specs_[s.key.j], settings_));
      found = law_of_classes_.emplace(pair_class, static_cast<int>(laws_.size()) - 1).first;
    }
    s.law = found->second;
  }
  slots_ = std::move(next);
  slot_loads_.assign(slots_.size(), SlotLoad{});
  for (std::size_t k = 0; k < slots_.size(); ++k) slot_loads_[k].touching = false;  // set by the next pass

  // Each body's slots, in key order: the order System adds them to the body's load.
  const std::size_t n = specs_.size();
  body_start_.assign(n + 1, 0);
  for (const Slot& s : slots_) {
    ++body_start_[s.key.i + 1];
    ++body_start_[s.key.j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) body_start_[k + 1] += body_start_[k];
  body_slots_.resize(body_start_[n]);
  std::vector<int> fill(body_start_.begin(), body_start_.end() - 1);
  // entries are slot * 2 + side (0: the body is the slot's i, 1: its j)
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    body_slots_[fill[slots_[k].key.i]++] = static_cast<int>(2 * k);
    body_slots_[fill[slots_[k].key.j]++] = static_cast<int>(2 * k + 1);
  }
  built_at_ = position_;
  ++rebuilds_;
}

// One contact point, as System::add_contact: normal -> cohesion -> Coulomb limit -> tangential.
// This pass and the resistance pass are `flatten`ed: every force function inlined into the loop body
// (measured 262 -> 235 ns a particle-step on the bench deck, the same bits).
void ParticleSystem::contact_pass() {
  const long count = static_cast<long>(slots_.size());
  detail::parallel_for(count, threads_, [&](long k) __attribute__((flatten)) {
    Slot& s = slots_[k];
    const int i = s.key.i, j = s.key.j;
    const BodyKinematics ki{position_[i], velocity_[i], angular_velocity_[i]};
    const BodyKinematics kj{position_[j], velocity_[j], angular_velocity_[j]};
    const ContactGeometry g = plate_[j] ? sphere_plate(ki, radius_[i], kj, plate_normal_[j])
                                        : sphere_sphere(ki, radius_[i], kj, radius_[j]);
    if (!(g.overlap > 0.0)) {  // contacts that do not appear this step lose their history (SPEC 3)
      s.touching = false;
      slot_loads_[k].touching = false;
      s.state = ContactState{};
      return;
    }
    if (!s.touching) s.state = new_contact_state(g, settings_);
    s.touching = true;
    const ContactForces f = contact_forces(laws_[s.law], g, s.state, settings_);
    s.normal = g.normal;
    s.overlap = g.overlap;
    s.normal_force = f.normal_force;
    s.cohesion = f.cohesion;
    s.tangential_force = f.tangential.force;
    s.sliding = f.tangential.sliding;
    SlotLoad& load = slot_loads_[k];
    load.touching = true;
    load.force_on_j = f.force_on_j;
    load.torque_i = f.torque_i;
    load.torque_j = f.torque_j;
  });
}

// Rolling and spinning of each touching sphere contact against the angular velocities the bodies
// would reach under every contact load (see the header for how this differs from System).
void ParticleSystem::resistance_pass() {
  const long count = static_cast<long>(slots_.size());
  const double dt = settings_.dt;
  auto predicted = [&](int body, const Vec3& torque) -> Vec3 {
    if (!free_[body]) return angular_velocity_[body];
    return angular_velocity_[body] + dt * inverse_inertia_[body] * torque;
  };
  detail::parallel_for(count, threads_, [&](long k) __attribute__((flatten)) {
    Slot& s = slots_[k];
    if (!s.touching) return;
    const int i = s.key.i, j = s.key.j;
    const PairLaw& pair = laws_[s.law];
    ContactGeometry g;
    g.normal = s.normal;
    g.overlap = s.overlap;
    g.radius_i = radius_[i];
    g.radius_j = plate_[j] ? kInfinity : radius_[j];
    g.j_is_plate = plate_[j];
    const InverseInertia inverse{inverse_inertia_[i], inverse_inertia_[j]};
    // Without a coefficient the torques are zero (as rolling.h and spinning.h return): skip the
    // predicted angular velocities they would not read.
    s.rolling = TorquePair{};
    if (pair.coefficients.rolling_friction > 0.0 && s.normal_force != 0.0)
      s.rolling = rolling_torque(g, predicted(i, loads_[i].torque), predicted(j, loads_[j].torque),
                                 pair.coefficients.rolling_friction, s.normal_force, inverse, dt);
    s.spinning = TorquePair{};
    if (pair.coefficients.spinning_friction > 0.0 && s.normal_force != 0.0) {
      const Vec3 torque_i = loads_[i].torque + s.rolling.on_i;
      const Vec3 torque_j = loads_[j].torque + s.rolling.on_j;
      s.spinning = spinning_torque(g, predicted(i, torque_i), predicted(j, torque_j),
                                   pair.coefficients.spinning_friction, s.normal_force, inverse, dt);
    }
  });
}

void ParticleSystem::compute_forces() {
  if (needs_rebuild()) rebuild();
  contact_pass();
  const long n = static_cast<long>(specs_.size());
  const bool gravity_on = time_ >= settings_.gravity_start;
  // Each body: gravity, then its contacts in key order (System's order of additions).
  detail::parallel_for(n, threads_, [&](long k) {
    BodyLoad load;
    if (gravity_on && free_[k]) load.force += mass_[k] * settings_.gravity;
    for (int at = body_start_[k]; at < body_start_[k + 1]; ++at) {
      const int entry = body_slots_[at];
      const SlotLoad& s = slot_loads_[entry >> 1];
      if (!s.touching) continue;
      if ((entry & 1) == 0) {
        load.force -= s.force_on_j;
        load.torque += s.torque_i;
      } else {
        load.force += s.force_on_j;
        load.torque += s.torque_j;
      }
    }
    loads_[k] = load;
  });
  resistance_pass();
  detail::parallel_for(n, threads_, [&](long k) {
    for (int at = body_start_[k]; at < body_start_[k + 1]; ++at) {
      const int entry = body_slots_[at];
      const Slot& s = slots_[entry >> 1];
      if (!s.touching) continue;
      const bool is_i = (entry & 1) == 0;
      loads_[k].torque += is_i ? s.rolling.on_i : s.rolling.on_j;
      loads_[k].torque += is_i ? s.spinning.on_i : s.spinning.on_j;
    }
  });
}

// Semi-implicit Euler, as System::integrate: v += dt F/m, w += dt T/I, then x += dt v.
void ParticleSystem::integrate() {
  const double dt = settings_.dt;
  const long n = static_cast<long>(specs_.size());
  detail::parallel_for(n, threads_, [&](long k) {
    if (plate_[k] || specs_[k].motion == Motion::fixed) return;
    if (free_[k]) {
      velocity_[k] += dt * loads_[k].force / mass_[k];
      angular_velocity_[k] += sphere_spin_increment(loads_[k].torque, inertia_[k], dt);
    }
    position_[k] += dt * velocity_[k];
  });
  ++steps_;
  time_ = static_cast<double>(steps_) * dt;
}

std::vector<ContactRecord> ParticleSystem::contacts() const {
  std::vector<ContactRecord> out;
  for (const Slot& s : slots_) {
    if (!s.touching) continue;
    ContactRecord r;
    r.key = {s.key.i, s.key.j, 0};
    r.normal = s.normal;
    r.overlap = s.overlap;
    r.normal_force = (s.normal_force - s.cohesion) * s.normal;
    r.cohesion_force = -s.cohesion * s.normal;
    r.tangential_force = s.tangential_force;
    r.rolling_torque = s.rolling.on_i;
    r.spinning_torque = s.spinning.on_i;
    r.sliding = s.sliding;
    out.push_back(r);
  }
  return out;
}

std::size_t ParticleSystem::sphere_contacts() const {
  std::size_t count = 0;
  for (const Slot& s : slots_) count += s.touching && !plate_[s.key.j];
  return count;
}

double ParticleSystem::kinetic_energy() const {
  // Fixed blocks summed in order: the same bits whatever the thread count.
  const std::size_t n = specs_.size();
  const long blocks = static_cast<long>((n + kEnergyBlock - 1) / kEnergyBlock);
  std::vector<double> partial(blocks, 0.0);
  detail::parallel_for(blocks, threads_, [&](long b) {
    double sum = 0.0;
    for (std::size_t k = b * kEnergyBlock; k < std::min(n, (b + 1) * kEnergyBlock); ++k)
      if (free_[k])
        sum += 0.5 * mass_[k] * velocity_[k].squaredNorm() + 0.5 * inertia_[k] * angular_velocity_[k].squaredNorm();
    partial[b] = sum;
  });
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace demcheck::solver
