// The recorded run's parameters against our Case: every difference becomes one readable line, so a
// divergence in the table can be traced to a setting before it is blamed on physics.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "recorded_run.h"

namespace demcheck::chrono {

namespace {

// Recorded values are printed to 5-6 digits; two parameters are "the same" within this.
constexpr double kSameRelative = 1e-6;

bool same(double recorded, double ours) {
  return std::abs(recorded - ours) <= kSameRelative * std::max(1.0, std::max(std::abs(recorded), std::abs(ours)));
}

// A pair of bodies uses the smaller of the two materials' values (physics.md sec. 1, Chrono's rule).
double pair_value(const Case& c, double Material::*field) {
  double value = INFINITY;
  for (const BodySpec& b : c.bodies) value = std::min(value, c.materials.at(b.material).*field);
  return value;
}

double pair_cohesion(const Case& c, bool& constant_law) {
  double force = INFINITY;
  constant_law = true;
  for (const BodySpec& b : c.bodies) {
    const Cohesion& law = c.materials.at(b.material).cohesion;
    if (law.model != CohesionModel::constant && law.model != CohesionModel::none) constant_law = false;
    force = std::min(force, law.model == CohesionModel::constant ? law.constant_force : 0.0);
  }
  return force;
}

const BodySpec* moving_body(const Case& c) {
  for (const BodySpec& b : c.bodies)
    if (b.motion == Motion::free && b.shape != Shape::plate) return &b;
  return nullptr;
}

const BodySpec* plate_body(const Case& c) {
  for (const BodySpec& b : c.bodies)
    if (b.shape == Shape::plate) return &b;
  return nullptr;
}

struct Comparison {
  std::vector<std::string> lines;
  bool defining = false;
  void check(const std::string& name, double recorded, double ours, bool scenario_parameter) {
    if (std::isnan(recorded) || same(recorded, ours)) return;
    lines.push_back(fmt::format("{}: recorded {}, our case {}", name, recorded, ours));
    defining = defining || scenario_parameter;
  }
  void differ(const std::string& line, bool scenario_parameter) {
    lines.push_back(line);
    defining = defining || scenario_parameter;
  }
};

}  // namespace

std::vector<std::string> compare_parameters(const RecordedSettings& r, const Case& c, bool& defining) {
  Comparison cmp;
  cmp.check("e", r.restitution, pair_value(c, &Material::restitution), true);
  cmp.check("mu", r.friction, pair_value(c, &Material::friction), true);
  cmp.check("mu_r", r.rolling_friction, pair_value(c, &Material::rolling_friction), true);
  cmp.check("mu_t", r.spinning_friction, pair_value(c, &Material::spinning_friction), true);
  bool constant_law = true;
  const double cohesion = pair_cohesion(c, constant_law);
  if (!constant_law) cmp.differ("cohesion: recorded a constant force, our case another cohesion law", true);
  cmp.check("cohesion force [N]", r.cohesion_force, cohesion, true);
  cmp.check("g [m/s^2]", r.gravity, c.gravity.norm(), true);
  cmp.check("dt [s]", r.dt, c.dt, false);
  cmp.check("characteristic velocity [m/s]", r.characteristic_velocity, c.characteristic_velocity, false);

  const BodySpec* plate = plate_body(c);
  for (const BodySpec& b : c.bodies) {
    if (b.shape == Shape::plate) continue;
    const Material& m = c.materials.at(b.material);
    cmp.check("E of " + b.name + " [Pa]", r.young, m.young, true);
    cmp.check("nu of " + b.name, r.poisson, m.poisson, true);
    if (b.shape == Shape::sphere) cmp.check("radius of " + b.name + " [m]", r.radius, b.radius, true);
    if (b.shape == Shape::box)
      for (int axis = 0; axis < 3; ++axis)
        cmp.check(fmt::format("edge {} of {} [m]", "xyz"[axis], b.name), r.box_edge, 2.0 * b.half_extents[axis], true);
    if (b.motion == Motion::free) cmp.check("mass of " + b.name + " [kg]", r.mass, b.mass, true);
    if (b.motion != Motion::free || b.shape == Shape::plate) continue;
    // Launch speeds: test 4 records the normal speed and the angle; the others the speed itself.
    if (!std::isnan(r.angle_deg) && plate != nullptr) {
      const Vec3 n = plate->normal.normalized();
      const double normal_speed = std::abs(b.velocity.dot(n));
      const double tangential_speed = (b.velocity - b.velocity.dot(n) * n).norm();
      cmp.check("normal speed of " + b.name + " [m/s]", r.speed, normal_speed, true);
      cmp.check("impact angle [deg]", r.angle_deg, std::atan2(tangential_speed, normal_speed) * 180.0 / std::numbers::pi, true);
    } else {
      cmp.check("speed of " + b.name + " [m/s]", r.speed, b.velocity.norm(), true);
    }
    cmp.check("angular speed of " + b.name + " [rad/s]", r.spin, b.angular_velocity.norm(), true);
  }

  const BodySpec* mover = moving_body(c);
  if (mover != nullptr) {
    const bool ours_box = mover->shape == Shape::box;
    const bool ours_locked = !ours_box && mover->lock_rotation;
    if (r.shape == "box" && !ours_box) cmp.differ("shape: recorded a box, our case a sphere", true);
    if (r.shape == "sphere" && ours_box) cmp.differ("shape: recorded a sphere, our case a box", true);
    if (r.shape == "sphere" && ours_locked)
      cmp.differ("shape: recorded a free sphere, our case a sphere with its rotation locked", true);
    if (r.shape == "sphere_norot" && !ours_locked)
      cmp.differ(std::string("shape: recorded a sphere with its rotation locked, our case a ") +
                     (ours_box ? "box" : "free sphere"), true);
  }
  if (r.plate != (plate != nullptr))
    cmp.differ(r.plate ? "plate: recorded with a plate, our case has none" : "plate: our case has a plate, the recorded run none", true);
  else if (r.plate)
    cmp.differ(fmt::format("plate: recorded a fixed 40 x {} x 40 m box of mass 1e9 kg (Chrono's effective "
                           "mass uses the fixed body's mass), our case an infinite fixed plane", r.plate_thickness),
               false);
  const bool ours_onestep = c.tangential == TangentialMode::onestep;
  if (r.onestep != ours_onestep)
    cmp.differ(std::string("tangential mode: recorded ") + (r.onestep ? "OneStep" : "MultiStep") + ", our case " +
                   to_string(c.tangential), false);
  if (r.clips_tension != c.no_tension)
    cmp.differ(std::string("normal force: ") +
                   (r.clips_tension ? "the sequential code clips F_n >= 0, our case lets it turn attractive"
                                    : "recorded unclipped, our case clips F_n >= 0 (no_tension)"), false);
  defining = cmp.defining;
  return cmp.lines;
}

}  // namespace demcheck::chrono
