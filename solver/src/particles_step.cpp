// One step of ParticleSystem (particles.h): the contact pass, each body's sums, the rolling and
// spinning pass, and the integration, as team loops of one parallel region (parallel.h); the W-lane
// passes themselves are in pair_pass.h.
#include <algorithm>
#include <cmath>

#include "demcheck/solver/particles.h"
#include "demcheck/solver/rolling.h"
#include "demcheck/solver/spinning.h"
#include "parallel.h"
#include "slot_fields.h"

namespace demcheck::solver {

using detail::get;
using detail::put;

// One contact point, as System::add_contact: normal -> cohesion -> Coulomb limit -> tangential.
// `flatten`ed: every force function inlined (measured 262 -> 235 ns a particle-step on the bench
// deck, the same bits).
__attribute__((flatten)) void ParticleSystem::contact_slot(long k) {
  const int i = slots_.body_i[k], j = slots_.body_j[k];
  const BodyKinematics ki{position_[i], velocity_[i], angular_velocity_[i]};
  const BodyKinematics kj{position_[j], velocity_[j], angular_velocity_[j]};
  const ContactGeometry g = plate_[j] ? sphere_plate(ki, radius_[i], kj, plate_normal_[j])
                                      : sphere_sphere(ki, radius_[i], kj, radius_[j]);
  if (!(g.overlap > 0.0)) {  // contacts that do not appear this step lose their history (physics.md sec. 3.2)
    slots_.touching[k] = 0;
    put(slots_.displacement, k, Vec3::Zero());
    slots_.impact_speed[k] = 0.0;
    for (auto* field : {&slots_.force_on_j, &slots_.torque_i, &slots_.torque_j}) put(*field, k, Vec3::Zero());
    return;
  }
  ContactState state = slots_.touching[k] ? ContactState{get(slots_.displacement, k), slots_.impact_speed[k]}
                                          : new_contact_state(g, settings_);
  const ContactForces f = contact_forces(coefficients_[slots_.law[k]], g, state, settings_);
  slots_.touching[k] = -1;
  put(slots_.displacement, k, state.tangential_displacement);
  slots_.impact_speed[k] = state.impact_speed;
  put(slots_.normal, k, g.normal);
  slots_.overlap[k] = g.overlap;
  slots_.normal_force[k] = f.normal_force;
  if (details_) {  // read by the records only
    put(slots_.tangential_force, k, f.tangential.force);
    slots_.sliding[k] = f.tangential.sliding ? -1 : 0;
  }
  put(slots_.force_on_j, k, f.force_on_j);
  put(slots_.torque_i, k, f.torque_i);
  put(slots_.torque_j, k, f.torque_j);
}

// run<W, plates>(first chunk, last chunk) over the sphere pairs and the plate contacts, in blocks of
// chunks (a thread takes runs of neighbouring slots), at the width lanes_, as team loops
// (compute_forces' region).
template <class Run>
void ParticleSystem::over_lanes(Run&& run, TeamSplit& pair_split, TeamSplit& plate_split) {
  constexpr long kChunksPerBlock = 16;
  const long plates = static_cast<long>(slots_.size()) - pair_count_;
  const long pair_chunks = (pair_count_ + lanes_ - 1) / lanes_, plate_chunks = (plates + lanes_ - 1) / lanes_;
  auto block = [&]<bool of_plates>(std::bool_constant<of_plates>, long b) {
    const long first = b * kChunksPerBlock;
    const long last = std::min(of_plates ? plate_chunks : pair_chunks, first + kChunksPerBlock);
    switch (lanes_) {
      case 8: run.template operator()<8, of_plates>(first, last); break;
      case 4: run.template operator()<4, of_plates>(first, last); break;
      default: run.template operator()<2, of_plates>(first, last); break;
    }
  };
  detail::team_for((pair_chunks + kChunksPerBlock - 1) / kChunksPerBlock, pair_split,
                   [&](long b) { block(std::false_type{}, b); }, false);  // the plates write other slots
  detail::team_for((plate_chunks + kChunksPerBlock - 1) / kChunksPerBlock, plate_split,
                   [&](long b) { block(std::true_type{}, b); });
  detail::settle(pair_split);
}

// The sphere pairs and then the plate contacts `lanes_` at a time (pair_pass.h), or every slot one
// at a time.
void ParticleSystem::contact_pass() {
  if (lanes_ == 1) {
    detail::team_for(static_cast<long>(slots_.size()), splits_.contacts, [&](long k) { contact_slot(k); });
    return;
  }
  over_lanes([&]<int W, bool plates>(long a, long b) { pair_contacts<W, plates>(a, b); }, splits_.contacts,
             splits_.plate_contacts);
}

// Rolling and spinning of one touching contact against the angular velocities the bodies would
// reach under every contact load (see the header for how this differs from System).
__attribute__((flatten)) void ParticleSystem::resistance_slot(long k) {
  if (!slots_.touching[k]) {
    slots_.rolling_lambda[k] = 0.0;
    put(slots_.rolling_axis, k, Vec3::Zero());
    put(slots_.spinning, k, Vec3::Zero());
    return;
  }
  const double dt = settings_.dt;
  auto predicted = [&](int body, const Vec3& torque) {
    return predicted_angular_velocity<double>(free_[body], angular_velocity_[body], inverse_inertia_[body], torque, dt);
  };
  const int i = slots_.body_i[k], j = slots_.body_j[k];
  const PairLaw& pair = laws_[slots_.law[k]];
  ContactGeometry g;
  g.normal = get(slots_.normal, k);
  g.overlap = slots_.overlap[k];
  g.radius_i = radius_[i];
  g.radius_j = plate_[j] ? kInfinity : radius_[j];
  g.j_is_plate = plate_[j];
  const InverseInertia inverse{inverse_inertia_[i], inverse_inertia_[j]};
  const double normal_force = slots_.normal_force[k];
  // Without a coefficient the torques are zero (as rolling.h and spinning.h return): skip the
  // predicted angular velocities they would not read.
  RollingResistance rolling;
  TorquePair spinning;
  if (pair.coefficients.rolling_friction > 0.0 && normal_force != 0.0)
    rolling = rolling_resistance(g, predicted_spin_[i], predicted_spin_[j], pair.coefficients.rolling_friction,
                                 normal_force, inverse, dt);
  if (pair.coefficients.spinning_friction > 0.0 && normal_force != 0.0) {
    const TorquePair on = rolling_torques(g, rolling);
    const Vec3 torque_i = torque_[i] + on.on_i;
    const Vec3 torque_j = torque_[j] + on.on_j;
    spinning = spinning_torque(g, predicted(i, torque_i), predicted(j, torque_j),
                               pair.coefficients.spinning_friction, normal_force, inverse, dt);
  }
  slots_.rolling_lambda[k] = rolling.lambda;
  put(slots_.rolling_axis, k, rolling.axis);
  if (!spins_) return;  // the spinning fields stay +0
  put(slots_.spinning, k, spinning.on_i);
}

void ParticleSystem::resistance_pass() {
  if (lanes_ == 1) {
    detail::team_for(static_cast<long>(slots_.size()), splits_.resistance, [&](long k) { resistance_slot(k); });
    return;
  }
  over_lanes([&]<int W, bool plates>(long a, long b) { pair_resistance<W, plates>(a, b); }, splits_.resistance,
             splits_.plate_resistance);
}

// One parallel region: the contact pass, each body's force and torque sums, then the rolling and
// spinning pass and each body's sums of those torques (a team loop each, pass after pass).
void ParticleSystem::compute_forces() {
  if (rebuild_due(largest_move_squared_)) rebuild();
  detail::in_one_region(team_items(), threads_, [&] { force_passes(); });
}

void ParticleSystem::force_passes() {
  contact_pass();
  force_sums();
  if (!rolls_ && !spins_) return;  // every rolling and spinning field is +0
  resistance_pass();
  torque_sums();
}

long ParticleSystem::team_items() const {
  return std::max(static_cast<long>(slots_.size()), static_cast<long>(specs_.size()));
}

// `steps` times integrate() then compute_forces(), in one parallel region until the list must be
// rebuilt between them (rebuild runs alone, then a region of the force passes, then the next steps):
// every thread sees the largest move after each integration (team_max).
void ParticleSystem::advance(long steps) {
  std::vector<double> partial(static_cast<std::size_t>(std::max(1, threads_)));  // a slot per thread
  for (long done = 0; done < steps;) {
    long completed = 0;  // steps integrated in this region
    bool rebuild_now = false;
    // (zeroed for each region: after a rebuild its team may be smaller than the last one)
    std::fill(partial.begin(), partial.end(), 0.0);
    detail::in_one_region(team_items(), threads_, [&] {
      for (long n = done; n < steps; ++n) {
        // the force passes read the new time (gravity_start); integrate does not. The last pass
        // of the step before ended with a barrier, and team_max has one before the passes.
#pragma omp master
        tick();
        const double largest = detail::team_max(integrate_blocks(), splits_.integration, partial.data(),
                                                [&](long b) { return integrate_block(b); });
        if (rebuild_due(largest)) {  // every thread: the passes run after the rebuild
#pragma omp single nowait
          {
            rebuild_now = true;
            completed = n + 1 - done;
          }
          return;
        }
        force_passes();
      }
#pragma omp single nowait
      completed = steps - done;
    });
    largest_move_squared_ = *std::max_element(partial.begin(), partial.end());
    done += completed;
    if (rebuild_now) {
      rebuild();
      detail::in_one_region(team_items(), threads_, [&] { force_passes(); });
    }
  }
}

// Each body: gravity, then its contacts in key order (System's order of additions): first the
// slots it is j of (+F, torque_j, which is torque_i for equal arms: equal_arms_), then those it is
// i of (-F, torque_i). Summed in locals and stored once (a store to force_ inside the loop would
// make the compiler reload every array's address after it). A slot that does not touch holds +0
// loads and torques, and adding them is adding nothing, to the bit: a sum that starts at +0 never
// becomes -0 in round-to-nearest (x + y is -0 only when both are -0), and s + (+0) = s - (+0) = s
// for every other s. So the sums need not ask which slots touch, and equal System's, which adds
// the touching contacts only. Then the angular velocity each body would reach under these loads
// (the rolling pass reads it).
void ParticleSystem::force_sums() {
  const bool gravity_on = time_ >= settings_.gravity_start;
  const int* entries = body_slots_.data();
  const double dt = settings_.dt;
  const double *fx = slots_.force_on_j[0].data(), *fy = slots_.force_on_j[1].data(), *fz = slots_.force_on_j[2].data();
  const double *tix = slots_.torque_i[0].data(), *tiy = slots_.torque_i[1].data(), *tiz = slots_.torque_i[2].data();
  // a sphere is the j of sphere pairs only (a plate slot's j is its plate)
  const bool pairs_store_j = !equal_arms_;
  detail::team_for(static_cast<long>(specs_.size()), splits_.forces, [&](long k) {
    const std::vector<double>* on_j = plate_[k] || pairs_store_j ? slots_.torque_j : slots_.torque_i;
    const double *tjx = on_j[0].data(), *tjy = on_j[1].data(), *tjz = on_j[2].data();
    double x = 0.0, y = 0.0, z = 0.0, tx = 0.0, ty = 0.0, tz = 0.0;
    if (gravity_on && free_[k]) {
      const Vec3& g = settings_.gravity;
      x += mass_[k] * g.x(), y += mass_[k] * g.y(), z += mass_[k] * g.z();
    }
    const int start = body_start_[k], split = body_split_[k], end = body_start_[k + 1];
    for (int at = start; at < split; ++at) {
      const int slot = entries[at];
      x += fx[slot], y += fy[slot], z += fz[slot];
      tx += tjx[slot], ty += tjy[slot], tz += tjz[slot];
    }
    for (int at = split; at < end; ++at) {
      const int slot = entries[at];
      x -= fx[slot], y -= fy[slot], z -= fz[slot];
      tx += tix[slot], ty += tiy[slot], tz += tiz[slot];
    }
    force_[k] = Vec3(x, y, z);
    torque_[k] = Vec3(tx, ty, tz);
    predicted_spin_[k] =
        predicted_angular_velocity<double>(free_[k], angular_velocity_[k], inverse_inertia_[k], torque_[k], dt);
  });
}

// Each body adds its contacts' rolling torques, (lambda r) u as j and (-lambda r) u as i
// (rolling.h rolling_torques, with this body's r), and their spinning torques, -t as j and +t as i
// (spinning.h), in key order (force_sums). A slot without these torques holds lambda = u = t = +0:
// it adds -0 or +0 to a sum that is never -0 (force_sums), which changes no bit. Without any
// spinning coefficient the spinning fields are +0: not read.
void ParticleSystem::torque_sums() {
  const int* entries = body_slots_.data();
  const double* lambda = slots_.rolling_lambda.data();
  const double *ux = slots_.rolling_axis[0].data(), *uy = slots_.rolling_axis[1].data(),
               *uz = slots_.rolling_axis[2].data();
  const double *sx = slots_.spinning[0].data(), *sy = slots_.spinning[1].data(), *sz = slots_.spinning[2].data();
  auto add = [&]<bool spinning>(std::bool_constant<spinning>) {
    detail::team_for(static_cast<long>(specs_.size()), splits_.torques, [&](long k) {
      const double lever = rolling_lever_[k];
      double x = torque_[k].x(), y = torque_[k].y(), z = torque_[k].z();
      const int start = body_start_[k], split = body_split_[k], end = body_start_[k + 1];
      for (int at = start; at < split; ++at) {
        const int slot = entries[at];
        const double scale = lambda[slot] * lever;
        x += scale * ux[slot], y += scale * uy[slot], z += scale * uz[slot];
        if constexpr (spinning) x -= sx[slot], y -= sy[slot], z -= sz[slot];
      }
      for (int at = split; at < end; ++at) {
        const int slot = entries[at];
        const double scale = -lambda[slot] * lever;
        x += scale * ux[slot], y += scale * uy[slot], z += scale * uz[slot];
        if constexpr (spinning) x += sx[slot], y += sy[slot], z += sz[slot];
      }
      torque_[k] = Vec3(x, y, z);
    });
  };
  if (spins_) add(std::true_type{});
  else add(std::false_type{});
}

// Semi-implicit Euler, as System::integrate: v += dt F/m, w += dt T/I, then x += dt v (W bodies at
// a time, pair_pass.h, or one); and how far the bodies have moved since the last rebuild (the next
// compute_forces reads it).
void ParticleSystem::integrate_body(long k) {
  if (!moves_[k]) return;
  const double dt = settings_.dt;
  if (free_[k]) {
    velocity_[k] += dt * force_[k] / mass_[k];
    angular_velocity_[k] += sphere_spin_increment(torque_[k], inertia_[k], dt);
  }
  position_[k] += dt * velocity_[k];
}

long ParticleSystem::integrate_blocks() const { return (static_cast<long>(specs_.size()) + lanes_ - 1) / lanes_; }

// Bodies [b lanes_, b lanes_ + lanes_): W at a time (a short last block one by one); then their
// motion blocks, and the largest squared move since the rebuild among them.
double ParticleSystem::integrate_block(long b) {
  const long n = static_cast<long>(specs_.size());
  const long first = b * lanes_, last = std::min(n, first + lanes_);
  if (last - first < lanes_ || lanes_ == 1) {
    for (long k = first; k < last; ++k) integrate_body(k);
  } else {
    switch (lanes_) {
      case 8: integrate_lanes<8>(b); break;
      case 4: integrate_lanes<4>(b); break;
      default: integrate_lanes<2>(b); break;
    }
  }
  double largest = 0.0;
  for (long k = first; k < last; ++k) {
    if (packs_motion()) pack_motion(k);
    largest = std::max(largest, (position_[k] - built_at_[k]).squaredNorm());
  }
  return largest;
}

void ParticleSystem::integrate() {
  largest_move_squared_ =
      detail::parallel_max(integrate_blocks(), threads_, [&](long b) { return integrate_block(b); });
  tick();
}

}  // namespace demcheck::solver
