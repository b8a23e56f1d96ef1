// The contact passes, W contacts at a time: the lanes are gathered from the slots, the
// contact pipeline of contact.h runs once on Pack<W> (the same function the one-contact path runs on
// double), and each lane's results are written back to its own slot. Included by one source file
// per instruction set (pair_pass_sse2.cpp, _avx2.cpp, _avx512.cpp), each compiled for its own
// target and instantiating its own width; `flatten` inlines every function the pass calls, so no
// inline function compiled for a wider target is shared with the rest of the program.
#pragma once

#include <algorithm>
#include <type_traits>

#include "demcheck/solver/contact.h"
#include "demcheck/solver/particles.h"
#include "demcheck/solver/spinning.h"

namespace demcheck::solver {

namespace pair_lanes {

// W neighbouring slots' field from `base` on; a short last chunk (`lanes` < W) repeats its last
// slot in the idle lanes, and nothing is stored from them.
template <class Lanes, class Value>
Lanes load(const std::vector<Value>& field, long base, int lanes) {
  constexpr int W = sizeof(Lanes) / sizeof(Value);
  if (lanes == W) return Lanes::load(field.data() + base);
  Value lane[W];
  for (int l = 0; l < W; ++l) lane[l] = field[base + std::min(l, lanes - 1)];
  return Lanes::load(lane);
}

template <class Lanes, class Value>
void store(std::vector<Value>& field, long base, int lanes, const Lanes& x) {
  constexpr int W = sizeof(Lanes) / sizeof(Value);
  if (lanes == W) return x.store(field.data() + base);
  Value lane[W];
  x.store(lane);
  for (int l = 0; l < lanes; ++l) field[base + l] = lane[l];
}

// The lanes' bodies: W neighbouring entries of `field` from `base` on, in place, or copied into
// `copy` for a short last chunk.
template <int W>
const int* lane_bodies(const std::vector<int>& field, long base, int lanes, int (&copy)[W]) {
  if (lanes == W) return field.data() + base;
  for (int l = 0; l < W; ++l) copy[l] = field[base + std::min(l, lanes - 1)];
  return copy;
}

// Each lane's body vector, the three doubles at first[stride * body[l]] on.
template <class T>
V3<T> gather(const double* first, int stride, const int* body) {
  constexpr int W = T::width;
  int index[W];
  for (int l = 0; l < W; ++l) index[l] = stride * body[l];
  return {T::gather(first, index), T::gather(first + 1, index), T::gather(first + 2, index)};
}

template <class T>
V3<T> gather(const std::vector<Vec3>& field, const int* body) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  return gather<T>(field.data()->data(), 3, body);
}

template <class T>
T gather(const std::vector<double>& field, const int* body) {
  return T::gather(field.data(), body);
}

template <class T>
TruthOf<T> gather(const std::vector<std::int64_t>& field, const int* body) {
  return TruthOf<T>::gather(field.data(), body);
}

// A body value of each lane: `shared` in every lane when the lanes have one law (it is the law's,
// ParticleSystem::LawBodies), else each lane's own from `field`.
template <class T, class Value>
auto law_or_gather(bool one_law, Value shared, const std::vector<Value>& field, const int* body) {
  if constexpr (std::is_same_v<Value, double>) return one_law ? T(shared) : gather<T>(field, body);
  else return one_law ? TruthOf<T>(shared != 0) : gather<T>(field, body);
}

template <class T>
V3<T> load(const std::vector<double> (&field)[3], long base, int lanes) {
  return {load<T>(field[0], base, lanes), load<T>(field[1], base, lanes), load<T>(field[2], base, lanes)};
}

template <class T>
void store(std::vector<double> (&field)[3], long base, int lanes, const V3<T>& x) {
  store(field[0], base, lanes, x.x);
  store(field[1], base, lanes, x.y);
  store(field[2], base, lanes, x.z);
}

// The exponents of the registries' models (normal_models.h, damping_models.h, tangential_models.h)
// as constants of the pass: the power functions then reduce to their square roots at compile time,
// and the pass holds no std::pow call (around which every vector register would be spilled). A law
// whose exponents are none of these runs with its own (LawExponents): the constants never decide a
// result, only speed.
template <double elastic, double damping, bool divided, double spring, double dashpot>
struct FixedExponents {
  static constexpr bool reads_impact_speed = divided;  // else v_o is neither read nor kept
  static bool match(const ContactCoefficients& c) {
    return c.normal.elastic_exponent == elastic && c.normal.damping_exponent == damping &&
           c.normal.damping_divided_by_impact_speed == divided && c.tangential.stiffness_exponent == spring &&
           c.tangential.damping_exponent == dashpot;
  }
  template <class T>
  static void apply(ContactCoefficientsOf<T>& law) {
    law.normal.elastic_exponent = elastic;
    law.normal.damping_exponent = damping;
    law.normal.damping_divided_by_impact_speed = divided;
    law.tangential.stiffness_exponent = spring;
    law.tangential.damping_exponent = dashpot;
  }
};
using HookeExponents = FixedExponents<1.0, 0.0, false, 0.0, 0.0>;
using HertzExponents = FixedExponents<1.5, 0.25, false, 0.5, 0.25>;
using FloresExponents = FixedExponents<1.5, 1.5, true, 0.5, 0.25>;
struct LawExponents {
  static constexpr bool reads_impact_speed = true;
  template <class T>
  static void apply(ContactCoefficientsOf<T>&) {}
};

}  // namespace pair_lanes

// The contact pass of sphere pairs (slots [0, pair_count_)) or of sphere-plate contacts (the rest),
// as contact_slot lane by lane. Chunk c holds the part's slots [c W, c W + W).
template <int W, bool plates>
__attribute__((flatten)) void ParticleSystem::pair_contacts(long first, long last) {
  using T = Pack<W>;
  using Truth = TruthOf<T>;
  using namespace pair_lanes;
  if (first >= last) return;
  const long offset = plates ? pair_count_ : 0;
  const long end = plates ? static_cast<long>(slots_.size()) : pair_count_;
  auto run = [&]<class Exponents>(Exponents) {
  for (long chunk = first; chunk < last; ++chunk) {
    const long base = offset + chunk * W;
    const int lanes = static_cast<int>(std::min<long>(W, end - base));
    int copy_i[W], copy_j[W];
    const int* body_i = lane_bodies(slots_.body_i, base, lanes, copy_i);
    const int* body_j = lane_bodies(slots_.body_j, base, lanes, copy_j);
    const BodyKinematicsOf<T> ki = kinematics<T>(body_i), kj = kinematics<T>(body_j);
    // one law in every lane (equal spheres): the law's bodies and coefficients are broadcast
    const bool one = one_law(base, lanes);
    const LawBodies& bodies = law_bodies_[slots_.law[base]];
    const T radius_i = law_or_gather<T>(one, bodies.radius_i, radius_, body_i);
    const T radius_j = law_or_gather<T>(one, bodies.radius_j, radius_, body_j);
    ContactCoefficientsOf<T> law = lane_coefficients<T>(base, lanes, one);
    Exponents::apply(law);

    ContactGeometryOf<T> g;
    if constexpr (plates) g = sphere_plate(ki, radius_i, kj, gather<T>(plate_normal_, body_j));
    else g = sphere_sphere(ki, radius_i, kj, radius_j);
    const Truth touching = g.overlap > T(0.0);
    // a contact that begins takes a fresh state
    const Truth was_touching = load<Truth>(slots_.touching, base, lanes);
    const ContactStateOf<T> fresh = new_contact_state(g, settings_);
    ContactStateOf<T> state;
    state.tangential_displacement =
        lanes::select(was_touching, load<T>(slots_.displacement, base, lanes), fresh.tangential_displacement);
    if constexpr (Exponents::reads_impact_speed)
      state.impact_speed = lanes::select(was_touching, load<T>(slots_.impact_speed, base, lanes), fresh.impact_speed);
    const ContactForcesOf<T> f = contact_forces(law, g, state, settings_);

    // contacts that do not appear this step lose their history (physics.md sec. 3.2); the rest of a slot that
    // does not touch is not read
    store(slots_.touching, base, lanes, touching);
    store(slots_.displacement, base, lanes, lanes::select(touching, state.tangential_displacement, lanes::zero<T>()));
    if constexpr (Exponents::reads_impact_speed)
      store(slots_.impact_speed, base, lanes, lanes::select(touching, state.impact_speed, T(0.0)));
    store(slots_.normal, base, lanes, g.normal);
    if (details_ || spins_) store(slots_.overlap, base, lanes, g.overlap);  // read by spinning and the records
    store(slots_.normal_force, base, lanes, f.normal_force);
    if (details_) {  // read by the records only
      store(slots_.tangential_force, base, lanes, f.tangential.force);
      store(slots_.sliding, base, lanes, f.tangential.sliding);
    }
    // +0 where the lane does not touch: the per-body sums add every slot (particles_step.cpp)
    const V3<T> none = lanes::zero<T>();
    store(slots_.force_on_j, base, lanes, lanes::select(touching, f.force_on_j, none));
    store(slots_.torque_i, base, lanes, lanes::select(touching, f.torque_i, none));
    if (plates || !equal_arms_) store(slots_.torque_j, base, lanes, lanes::select(touching, f.torque_j, none));
  }
  };
  // every law of a run has its model's exponents (make_pair_law builds them all for settings.model)
  const ContactCoefficients& law = coefficients_[slots_.law[offset + first * W]];
  if (HertzExponents::match(law)) run(HertzExponents{});
  else if (HookeExponents::match(law)) run(HookeExponents{});
  else if (FloresExponents::match(law)) run(FloresExponents{});
  else run(LawExponents{});
}

// The lanes' bodies' positions, velocities and angular velocities: 8 lanes transpose 8 bodies'
// blocks of motion_ and gather w_z; other widths gather every component.
template <class T>
BodyKinematicsOf<T> ParticleSystem::kinematics(const int* body) const {
  using namespace pair_lanes;
#if defined(__AVX512F__)
  if constexpr (T::width == 8) {
    const double* rows[8];
    int index[8];
    for (int l = 0; l < 8; ++l) {
      rows[l] = motion_.data() + 8 * body[l];
      index[l] = 3 * body[l];
    }
    Pack<8> c[8];
    lanes::transpose8(rows, c);
    const T spin_z = T::gather(angular_velocity_.data()->data() + 2, index);
    return {{c[0], c[1], c[2]}, {c[3], c[4], c[5]}, {c[6], c[7], spin_z}};
  }
#endif
  return {gather<T>(position_, body), gather<T>(velocity_, body), gather<T>(angular_velocity_, body)};
}

// Whether slots [base, base + lanes) share one law (always, when the system has one).
inline bool ParticleSystem::one_law(long base, int lanes) const {
  if (laws_.size() == 1) return true;
  const int* law = slots_.law.data() + base;
  bool same = true;
  for (int l = 1; l < lanes; ++l) same &= law[l] == law[0];
  return same;
}

template <class T, class Value>
T ParticleSystem::lane_values(long base, int lanes, bool one, Value value) const {
  if (one) return T(value(slots_.law[base]));
  T each;
  for (int l = 0; l < T::width; ++l) each.set(l, value(slots_.law[base + std::min(l, lanes - 1)]));
  return each;
}

// The law of each lane: one law in every lane (equal spheres) is broadcast.
template <class T>
ContactCoefficientsOf<T> ParticleSystem::lane_coefficients(long base, int lanes, bool one) const {
  ContactCoefficientsOf<T> law;
  const ContactCoefficients& first = coefficients_[slots_.law[base]];
  law.normal.elastic_exponent = first.normal.elastic_exponent;  // the model's: the same in every law
  law.normal.damping_exponent = first.normal.damping_exponent;
  law.normal.damping_divided_by_impact_speed = first.normal.damping_divided_by_impact_speed;
  law.tangential.stiffness_exponent = first.tangential.stiffness_exponent;
  law.tangential.damping_exponent = first.tangential.damping_exponent;
  auto of = [&](auto field) {
    return lane_values<T>(base, lanes, one, [&](int k) { return field(coefficients_[k]); });
  };
  using C = const ContactCoefficients&;
  law.normal.stiffness = of([](C c) { return c.normal.stiffness; });
  law.normal.damping = of([](C c) { return c.normal.damping; });
  law.tangential.stiffness = of([](C c) { return c.tangential.stiffness; });
  law.tangential.damping = of([](C c) { return c.tangential.damping; });
  law.friction = of([](C c) { return c.friction; });
  law.cohesion = of([](C c) { return c.cohesion; });
  return law;
}

// The rolling and spinning pass of sphere pairs or of sphere-plate contacts, as resistance_slot
// lane by lane (a plate: r_j infinite, no lever).
template <int W, bool plates>
__attribute__((flatten)) void ParticleSystem::pair_resistance(long first, long last) {
  using T = Pack<W>;
  using Truth = TruthOf<T>;
  using namespace pair_lanes;
  const long offset = plates ? pair_count_ : 0;
  const long end = plates ? static_cast<long>(slots_.size()) : pair_count_;
  for (long chunk = first; chunk < last; ++chunk) {
    const long base = offset + chunk * W;
    const int lanes = static_cast<int>(std::min<long>(W, end - base));
    const Truth touching = load<Truth>(slots_.touching, base, lanes);
    // without a coefficient or a touching contact in any lane the torques are zero (the functions
    // give zero lane by lane)
    RollingResistanceOf<T> rolling;
    TorquePairOf<T> spinning;
    if (lanes::any(touching)) {
      int copy_i[W], copy_j[W];
      const int* body_i = lane_bodies(slots_.body_i, base, lanes, copy_i);
      const int* body_j = lane_bodies(slots_.body_j, base, lanes, copy_j);
      const bool one = one_law(base, lanes);
      const T rolling_friction =
          lane_values<T>(base, lanes, one, [&](int k) { return laws_[k].coefficients.rolling_friction; });
      const T spinning_friction =
          lane_values<T>(base, lanes, one, [&](int k) { return laws_[k].coefficients.spinning_friction; });
      const LawBodies& bodies = law_bodies_[slots_.law[base]];
      ContactGeometryOf<T> g;
      g.normal = load<T>(slots_.normal, base, lanes);
      g.overlap = load<T>(slots_.overlap, base, lanes);
      g.radius_i = law_or_gather<T>(one, bodies.radius_i, radius_, body_i);
      g.radius_j = plates ? T(kInfinity) : law_or_gather<T>(one, bodies.radius_j, radius_, body_j);
      g.j_is_plate = plates;
      const T normal_force = load<T>(slots_.normal_force, base, lanes);
      const InverseInertiaOf<T> inverse{law_or_gather<T>(one, bodies.inverse_inertia_i, inverse_inertia_, body_i),
                                        law_or_gather<T>(one, bodies.inverse_inertia_j, inverse_inertia_, body_j)};
      if (lanes::any(rolling_friction > T(0.0)))
        rolling = rolling_resistance(g, gather<T>(predicted_spin_, body_i), gather<T>(predicted_spin_, body_j),
                                     rolling_friction, normal_force, inverse, settings_.dt);
      if (lanes::any(spinning_friction > T(0.0))) {
        // against the angular velocities under every load but this contact's spinning torque
        const V3<T> spin_i = gather<T>(angular_velocity_, body_i), spin_j = gather<T>(angular_velocity_, body_j);
        const V3<T> torque_i = gather<T>(torque_, body_i), torque_j = gather<T>(torque_, body_j);
        const TruthOf<T> free_i = law_or_gather<T>(one, bodies.free_i, free_lanes_, body_i);
        const TruthOf<T> free_j = law_or_gather<T>(one, bodies.free_j, free_lanes_, body_j);
        const TorquePairOf<T> on = rolling_torques(g, rolling);
        spinning = spinning_torque(
            g, predicted_angular_velocity<T>(free_i, spin_i, inverse.body_i, V3<T>(torque_i + on.on_i), settings_.dt),
            predicted_angular_velocity<T>(free_j, spin_j, inverse.body_j, V3<T>(torque_j + on.on_j), settings_.dt),
            spinning_friction, normal_force, inverse, settings_.dt);
      }
    }
    const V3<T> none = lanes::zero<T>();  // +0 where the lane does not touch (particles_step.cpp)
    store(slots_.rolling_lambda, base, lanes, lanes::select(touching, rolling.lambda, T(0.0)));
    store(slots_.rolling_axis, base, lanes, lanes::select(touching, rolling.axis, none));
    if (!spins_) continue;  // the spinning fields stay +0
    store(slots_.spinning, base, lanes, lanes::select(touching, spinning.on_i, none));
  }
}

// Semi-implicit Euler of bodies [W block, W block + W), as integrate_body one by one: their 3 W
// components, W at a time (a Vec3 array is 3 doubles a body, so W bodies are 3 packs of W
// components, whatever the axis of each), with each component's m, I and masks.
template <int W>
__attribute__((flatten)) void ParticleSystem::integrate_lanes(long block) {
  using T = Pack<W>;
  using Truth = TruthOf<T>;
  const T dt(settings_.dt);
  for (long at = 3 * W * block, end = at + 3 * W; at < end; at += W) {
    const Truth free = Truth::load(component_free_.data() + at), moves = Truth::load(component_moves_.data() + at);
    double* v = velocity_.data()->data() + at;
    double* w = angular_velocity_.data()->data() + at;
    double* x = position_.data()->data() + at;
    const T force = T::load(force_.data()->data() + at), torque = T::load(torque_.data()->data() + at);
    const T velocity = lanes::select(free, T(T::load(v) + dt * force / T::load(component_mass_.data() + at)), T::load(v));
    const T spin = lanes::select(free, T(T::load(w) + dt * torque / T::load(component_inertia_.data() + at)), T::load(w));
    velocity.store(v);
    spin.store(w);
    lanes::select(moves, T(T::load(x) + dt * velocity), T::load(x)).store(x);
  }
}

}  // namespace demcheck::solver
