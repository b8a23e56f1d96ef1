#include "demcheck/solver/system.h"

#include <cmath>
#include <stdexcept>

#include "demcheck/solver/geometry.h"
#include "demcheck/solver/rolling.h"
#include "demcheck/solver/spinning.h"

namespace demcheck::solver {

namespace {

constexpr int kBoxCorners = 8;

BodyKinematics kinematics(const Body& b) { return {b.position, b.velocity, b.angular_velocity}; }

}  // namespace

Vec3 principal_inertia(const Body& body) {
  if (body.shape == Shape::sphere) {
    const double inertia = 0.4 * body.mass * body.radius * body.radius;  // 2/5 m r^2
    return Vec3::Constant(inertia);
  }
  const Vec3 h2 = body.half_extents.cwiseProduct(body.half_extents);
  return body.mass / 3.0 * Vec3(h2.y() + h2.z(), h2.x() + h2.z(), h2.x() + h2.y());
}

Vec3 box_corner(const Body& box, int k) {
  const Vec3 sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
  return box.position + box.orientation * box.half_extents.cwiseProduct(sign);
}

System::System(std::vector<Body> bodies, Settings settings)
    : bodies_(std::move(bodies)), settings_(settings) {
  const std::size_t n = bodies_.size();
  pair_laws_.resize(n * n);
  loads_.resize(n);
  for (Body& b : bodies_)
    if (b.shape == Shape::plate) b.plate_normal.normalize();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b) pair_laws_[a * n + b] = make_pair_law(bodies_[a], bodies_[b], settings_);
}

double System::kinetic_energy() const {
  double total = 0.0;
  for (const Body& b : bodies_) {
    if (!moves_freely(b)) continue;
    const Vec3 w = b.orientation.conjugate() * b.angular_velocity;
    total += 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * w.dot(principal_inertia(b).cwiseProduct(w));
  }
  return total;
}

double System::inverse_inertia_scalar(int body) const {
  const Body& b = bodies_[body];
  if (!moves_freely(b) || b.lock_rotation) return 0.0;
  return 1.0 / principal_inertia(b).minCoeff();
}

// One contact point (contact.h), then the loads on both bodies. Rolling and spinning come after
// every contact force (add_resistance).
void System::add_contact(const ContactKey& key, const ContactGeometry& g, const PairLaw& pair,
                         std::map<ContactKey, ContactState>& next_states) {
  auto found = states_.find(key);
  ContactState state = found != states_.end() ? found->second : new_contact_state(g, settings_);
  const ContactForces f = contact_forces(pair, g, state, settings_);
  loads_[key.body_j].force += f.force_on_j;
  loads_[key.body_i].force -= f.force_on_j;
  loads_[key.body_i].torque += f.torque_i;
  loads_[key.body_j].torque += f.torque_j;

  ContactRecord record;
  record.key = key;
  record.normal = g.normal;
  record.overlap = g.overlap;
  record.normal_force = f.normal_force_on_j;
  record.cohesion_force = -f.cohesion * g.normal;
  record.tangential_force = f.tangential.force;
  record.sliding = f.tangential.sliding;
  contacts_.push_back(record);
  if (bodies_[key.body_i].shape == Shape::sphere) resisted_.push_back({contacts_.size() - 1, g, f.normal_force});
  next_states.emplace(key, state);
}

Vec3 System::predicted_angular_velocity(int body) const {
  const Body& b = bodies_[body];
  if (!moves_freely(b)) return b.angular_velocity;
  return b.angular_velocity + settings_.dt * inverse_inertia_scalar(body) * loads_[body].torque;
}

// Rolling and spinning resistance of the sphere contacts, each against the angular velocities the
// bodies would reach under every load applied so far (the no-reversal guard of rolling.h).
void System::add_resistance() {
  for (const ResistedContact& r : resisted_) {
    ContactRecord& record = contacts_[r.record];
    const int i = record.key.body_i, j = record.key.body_j;
    const PairLaw& pair = pair_laws_[pair_index(i, j)];
    const InverseInertia inverse{inverse_inertia_scalar(i), inverse_inertia_scalar(j)};
    const TorquePair rolling = rolling_torque(r.geometry, predicted_angular_velocity(i), predicted_angular_velocity(j),
                                              pair.coefficients.rolling_friction, r.normal_force, inverse, settings_.dt);
    loads_[i].torque += rolling.on_i;
    loads_[j].torque += rolling.on_j;
    const TorquePair spinning =
        spinning_torque(r.geometry, predicted_angular_velocity(i), predicted_angular_velocity(j),
                        pair.coefficients.spinning_friction, r.normal_force, inverse, settings_.dt);
    loads_[i].torque += spinning.on_i;
    loads_[j].torque += spinning.on_j;
    record.rolling_torque = rolling.on_i;
    record.spinning_torque = spinning.on_i;
  }
}

void System::compute_forces() {
  for (BodyLoad& load : loads_) load = BodyLoad{};
  contacts_.clear();
  resisted_.clear();
  const bool gravity_on = time_ >= settings_.gravity_start;
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    if (gravity_on && moves_freely(bodies_[k])) loads_[k].force += bodies_[k].mass * settings_.gravity;

  // Contacts that do not appear this step lose their history (physics.md sec. 3.2).
  std::map<ContactKey, ContactState> next_states;
  const int n = static_cast<int>(bodies_.size());
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const PairLaw& pair = pair_laws_[pair_index(a, b)];
      if (!pair.can_touch) continue;
      const Body& i = bodies_[a];
      const Body& j = bodies_[b];
      if (j.shape == Shape::plate) {
        if (i.shape == Shape::sphere) {
          const ContactGeometry g = sphere_plate(kinematics(i), i.radius, kinematics(j), j.plate_normal);
          if (g.overlap > 0.0) add_contact({a, b, 0}, g, pair, next_states);
        } else {
          for (int corner = 0; corner < kBoxCorners; ++corner) {
            const ContactGeometry g =
                corner_plate(kinematics(i), box_corner(i, corner), i.corner_radius, kinematics(j), j.plate_normal);
            if (g.overlap > 0.0) add_contact({a, b, corner}, g, pair, next_states);
          }
        }
      } else if (a < b) {  // sphere-sphere, each pair once
        const ContactGeometry g = sphere_sphere(kinematics(i), i.radius, kinematics(j), j.radius);
        if (g.overlap > 0.0) add_contact({a, b, 0}, g, pair, next_states);
      }
    }
  }
  states_ = std::move(next_states);
  add_resistance();
}

// Semi-implicit (symplectic) Euler, as Chrono's SMC integrator: v += dt F/m, then x += dt v.
// It is first order for dissipative forces and conserves a shadow energy for the elastic part, so
// the rebound speed of an elastic contact is accurate to O(dt^2); the dt sweep tests measure the order.
void System::integrate() {
  const double dt = settings_.dt;
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    Body& b = bodies_[k];
    if (b.shape == Shape::plate || b.motion == Motion::fixed) continue;
    if (b.motion == Motion::free) {
      b.velocity += dt * loads_[k].force / b.mass;
      if (b.lock_rotation) {
        // translates only: its angular velocity stays as given (zero, scenario_bodies.cpp)
      } else if (b.shape == Shape::sphere) {
        b.angular_velocity += sphere_spin_increment(loads_[k].torque, principal_inertia(b).x(), dt);
      } else {
        // Euler's equations in the world frame: I dw/dt = T - w x (I w).
        const Mat3 rotation = b.orientation.toRotationMatrix();
        const Mat3 inertia = rotation * principal_inertia(b).asDiagonal() * rotation.transpose();
        const Vec3 gyroscopic = b.angular_velocity.cross(inertia * b.angular_velocity);
        b.angular_velocity += dt * inertia.ldlt().solve(loads_[k].torque - gyroscopic);
      }
    }
    b.position += dt * b.velocity;
    const double angle = b.angular_velocity.norm() * dt;
    if (angle > 0.0) {
      const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle, b.angular_velocity.normalized()));
      b.orientation = (turn * b.orientation).normalized();
    }
  }
  ++steps_;
  time_ = static_cast<double>(steps_) * dt;  // counted, not accumulated: no drift in t
}

double System::shortest_contact_time(double impact_speed) const {
  double shortest = kInfinity;
  for (const PairLaw& pair : pair_laws_)
    if (pair.can_touch) shortest = std::min(shortest, contact_time(pair, settings_.model, impact_speed));
  return shortest;
}

}  // namespace demcheck::solver
