#include "demcheck/solver/particles.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "demcheck/solver/rolling.h"
#include "parallel.h"
#include "slot_fields.h"

namespace demcheck::solver {

using detail::get;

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

std::vector<int> available_lanes() {
  std::vector<int> widths;
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma")) widths.push_back(8);
  if (__builtin_cpu_supports("avx2")) widths.push_back(4);
  widths.push_back(2);  // SSE2: every x86-64
  widths.push_back(1);
  return widths;
}

ParticleSystem::ParticleSystem(std::vector<Body> bodies, Settings settings, ParticleOptions options)
    : specs_(std::move(bodies)), settings_(settings), threads_(std::max(1, options.threads)) {
  const std::vector<int> widths = available_lanes();
  lanes_ = options.lanes == 0 ? widths.front() : options.lanes;
  if (std::find(widths.begin(), widths.end(), lanes_) == widths.end())
    throw std::invalid_argument("solver: this CPU cannot compute " + std::to_string(options.lanes) +
                                " sphere pairs at once (it can: " + [&] {
                                  std::string list;
                                  for (int w : widths) list += (list.empty() ? "" : ", ") + std::to_string(w);
                                  return list;
                                }() + ")");
  const std::size_t n = specs_.size();
  position_.resize(n);
  velocity_.resize(n);
  angular_velocity_.resize(n);
  plate_normal_.resize(n, Vec3::UnitZ());
  radius_.resize(n, 0.0);
  rolling_lever_.resize(n, 0.0);
  mass_.resize(n, 0.0);
  inertia_.resize(n, 0.0);
  inverse_inertia_.resize(n, 0.0);
  free_.resize(n, 0);
  moves_.resize(n, 0);
  free_lanes_.resize(n, 0);
  plate_.resize(n, 0);
  force_.resize(n, Vec3::Zero());
  torque_.resize(n, Vec3::Zero());
  component_mass_.resize(3 * n, 1.0);
  component_inertia_.resize(3 * n, 1.0);
  component_free_.resize(3 * n, 0);
  component_moves_.resize(3 * n, 0);
  predicted_spin_.resize(n, Vec3::Zero());
  double smallest = kInfinity;
  for (std::size_t k = 0; k < n; ++k) {
    Body& b = specs_[k];
    if (b.shape == Shape::box)
      throw std::invalid_argument("solver: the many-body path has spheres and plates only, not box '" + b.name + "'");
    if (b.lock_rotation)
      throw std::invalid_argument("solver: the many-body path turns every sphere; '" + b.name + "' has its rotation locked");
    if (b.shape == Shape::plate) b.plate_normal.normalize();
    position_[k] = b.position;
    velocity_[k] = b.velocity;
    angular_velocity_[k] = b.angular_velocity;
    plate_normal_[k] = b.plate_normal;
    radius_[k] = b.radius;
    rolling_lever_[k] = b.shape == Shape::plate ? 0.0 : b.radius;
    mass_[k] = b.mass;
    free_[k] = moves_freely(b);
    moves_[k] = b.shape != Shape::plate && b.motion != Motion::fixed;
    free_lanes_[k] = free_[k] ? -1 : 0;
    for (std::size_t d = 3 * k; d < 3 * k + 3; ++d) {
      component_free_[d] = free_[k] ? -1 : 0;
      component_moves_[d] = moves_[k] ? -1 : 0;
      component_mass_[d] = free_[k] ? b.mass : 1.0;  // (1: a body that does not respond divides by nothing)
    }
    plate_[k] = b.shape == Shape::plate;
    if (plate_[k]) {
      plates_.push_back(static_cast<int>(k));
    } else {
      spheres_.push_back(static_cast<int>(k));
      inertia_[k] = principal_inertia(b).x();
      if (free_[k]) std::fill_n(component_inertia_.begin() + 3 * k, 3, inertia_[k]);
      // as System::inverse_inertia_scalar
      inverse_inertia_[k] = free_[k] ? 1.0 / principal_inertia(b).minCoeff() : 0.0;
      smallest = std::min(smallest, b.radius);
    }
  }
  std::map<decltype(law_class(specs_[0])), int> classes;
  class_of_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    class_of_[k] = classes.emplace(law_class(specs_[k]), static_cast<int>(classes.size())).first->second;
  if (packs_motion()) {
    motion_.resize(8 * n);
    for (std::size_t k = 0; k < n; ++k) pack_motion(static_cast<long>(k));
  }
  skin_ = options.skin > 0.0 ? options.skin : (std::isfinite(smallest) ? kDefaultSkinPerDiameter * 2.0 * smallest : 0.0);
  rebuild();
}

double ParticleSystem::shortest_contact_time(double impact_speed) const {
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
      if (pair.can_touch) shortest = std::min(shortest, contact_time(pair, settings_.model, impact_speed));
    }
  return shortest;
}

bool ParticleSystem::rebuild_due(double largest_move_squared) const {
  return std::sqrt(largest_move_squared) > 0.5 * skin_;
}

void ParticleSystem::tick() {
  ++steps_;
  time_ = static_cast<double>(steps_) * settings_.dt;  // counted, not accumulated: no drift in t
}

void ParticleSystem::pack_motion(long body) {
  double* block = motion_.data() + 8 * body;
  for (int d = 0; d < 3; ++d) {
    block[d] = position_[body][d];
    block[3 + d] = velocity_[body][d];
  }
  block[6] = angular_velocity_[body].x();
  block[7] = angular_velocity_[body].y();
}

void ParticleSystem::Slots::resize(std::size_t n) {
  body_i.assign(n, 0);
  body_j.assign(n, 0);
  law.assign(n, 0);
  touching.assign(n, 0);
  impact_speed.assign(n, 0.0);
  overlap.assign(n, 0.0);
  normal_force.assign(n, 0.0);
  sliding.assign(n, 0);
  for (int d = 0; d < 3; ++d)
    for (std::vector<double>* field :
         {displacement, normal, tangential_force, force_on_j, torque_i, torque_j, rolling_axis, spinning})
      field[d].assign(n, 0.0);
  rolling_lambda.assign(n, 0.0);
}

void ParticleSystem::rebuild() {
  // Candidates: sphere pairs within the skin, and each sphere against each plate it is within the
  // skin of. Sorted by key, which is System's order of contacts.
  std::vector<PairKey> keys = sphere_pairs_within({&spheres_, &position_, &radius_}, skin_, threads_);
  for (int s : spheres_)
    for (int p : plates_)
      if (radius_[s] - (position_[s] - position_[p]).dot(plate_normal_[p]) > -skin_) keys.push_back({s, p});
  std::sort(keys.begin(), keys.end());

  // Where each key goes (sphere pairs first, then plates, each in key order); laws by class of the
  // two bodies (built once per pair of classes), history by body pair.
  const std::size_t count = keys.size();
  long pairs = 0;
  for (const PairKey& key : keys) pairs += !plate_[key.j];
  Slots next;
  next.resize(count);
  std::vector<int> order(count);
  long pair_at = 0, plate_at = pairs;
  std::size_t old = 0;  // walks key_order_
  for (std::size_t k = 0; k < count; ++k) {
    const PairKey key = keys[k];
    const int at = static_cast<int>(plate_[key.j] ? plate_at++ : pair_at++);
    order[k] = at;
    next.body_i[at] = key.i;
    next.body_j[at] = key.j;
    while (old < key_order_.size() && slots_.key(key_order_[old]) < key) ++old;
    if (old < key_order_.size() && slots_.key(key_order_[old]) == key) {
      const int from = key_order_[old];  // history and law
      next.law[at] = slots_.law[from];
      next.touching[at] = slots_.touching[from];
      next.impact_speed[at] = slots_.impact_speed[from];
      for (int d = 0; d < 3; ++d) next.displacement[d][at] = slots_.displacement[d][from];
      continue;
    }
    const auto pair_class = std::make_pair(class_of_[key.i], class_of_[key.j]);
    auto found = law_of_classes_.find(pair_class);
    if (found == law_of_classes_.end()) {
      laws_.push_back(make_pair_law(specs_[key.i], specs_[key.j], settings_));
      coefficients_.push_back(contact_coefficients(laws_.back()));
      rolls_ = rolls_ || laws_.back().coefficients.rolling_friction > 0.0;
      spins_ = spins_ || laws_.back().coefficients.spinning_friction > 0.0;
      equal_arms_ = equal_arms_ && (plate_[key.j] || radius_[key.i] == radius_[key.j]);
      law_bodies_.push_back({radius_[key.i], radius_[key.j], inverse_inertia_[key.i], inverse_inertia_[key.j],
                             free_lanes_[key.i], free_lanes_[key.j]});
      found = law_of_classes_.emplace(pair_class, static_cast<int>(laws_.size()) - 1).first;
    }
    next.law[at] = found->second;
  }
  slots_ = std::move(next);
  key_order_ = std::move(order);
  pair_count_ = pairs;

  // Each body's slots, in key order: the order System adds them to the body's load. A body is the
  // j of the keys (i, k) with i < k and the i of the keys (k, j): so its slots as j all come before
  // its slots as i, and body_split_ marks where the second run begins.
  const std::size_t n = specs_.size();
  std::vector<int> as_j(n, 0), as_i(n, 0);
  for (std::size_t k = 0; k < count; ++k) {
    ++as_i[slots_.body_i[k]];
    ++as_j[slots_.body_j[k]];
  }
  body_start_.assign(n + 1, 0);
  body_split_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    body_split_[k] = body_start_[k] + as_j[k];
    body_start_[k + 1] = body_split_[k] + as_i[k];
  }
  body_slots_.resize(body_start_[n]);
  std::vector<int> fill_j(body_start_.begin(), body_start_.end() - 1), fill_i(body_split_);
  for (int at : key_order_) {
    const int i = slots_.body_i[at], j = slots_.body_j[at];
    if (fill_i[j] != body_split_[j])  // a key (j, x) came before this (i, j): not key order
      throw std::logic_error("solver: a body's slots as j do not all come before its slots as i");
    body_slots_[fill_i[i]++] = at;
    body_slots_[fill_j[j]++] = at;
  }
  built_at_ = position_;
  largest_move_squared_ = 0.0;
  ++rebuilds_;
}

std::vector<BodyLoad> ParticleSystem::loads() const {
  std::vector<BodyLoad> out(specs_.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = body_load(static_cast<int>(k));
  return out;
}

std::vector<ContactRecord> ParticleSystem::contacts() const {
  if (!details_) throw std::logic_error("solver: contacts() of a ParticleSystem that keeps no contact details");
  std::vector<ContactRecord> out;
  for (int k : key_order_) {
    if (!slots_.touching[k]) continue;
    ContactRecord r;
    r.key = {slots_.body_i[k], slots_.body_j[k], 0};
    r.normal = get(slots_.normal, k);
    r.overlap = slots_.overlap[k];
    const double cohesion = coefficients_[slots_.law[k]].cohesion;  // a constant of the law (contact.h)
    r.normal_force = (slots_.normal_force[k] - cohesion) * r.normal;
    r.cohesion_force = -cohesion * r.normal;
    r.tangential_force = get(slots_.tangential_force, k);
    ContactGeometry g;  // what rolling_torques reads of it
    g.radius_i = radius_[slots_.body_i[k]];
    g.radius_j = rolling_lever_[slots_.body_j[k]];
    g.j_is_plate = plate_[slots_.body_j[k]];
    r.rolling_torque = rolling_torques(g, RollingResistance{slots_.rolling_lambda[k], get(slots_.rolling_axis, k)}).on_i;
    r.spinning_torque = get(slots_.spinning, k);
    r.sliding = slots_.sliding[k] != 0;
    out.push_back(r);
  }
  return out;
}

std::size_t ParticleSystem::sphere_contacts() const {
  std::size_t count = 0;
  for (long k = 0; k < pair_count_; ++k) count += slots_.touching[k] != 0;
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
