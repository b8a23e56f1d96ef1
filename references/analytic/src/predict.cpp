#include "demcheck/analytic/predict.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "demcheck/analytic/closed_forms.h"

namespace demcheck::analytic {
namespace {

using Expectations = std::map<std::string, Expectation>;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double degrees_per_radian = 180.0 / std::numbers::pi;
// Two sweep cases share a threshold angle if their angles agree to this relative width.
constexpr double same_threshold_relative = 1e-12;

[[noreturn]] void missing(const Case& c, const std::string& what) {
  throw std::invalid_argument("predict: case '" + c.label + "' of " + c.test + " has no " + what);
}

const BodySpec* find_plate(const Case& c) {
  for (const auto& b : c.bodies)
    if (b.shape == Shape::plate) return &b;
  return nullptr;
}

const BodySpec& moving_body(const Case& c) {
  for (const auto& b : c.bodies)
    if (b.motion == Motion::free) return b;
  missing(c, "free body");
}

// The first sphere other than `moving`, else the plate.
const BodySpec& partner_of(const Case& c, const BodySpec& moving) {
  for (const auto& b : c.bodies)
    if (&b != &moving && b.shape == Shape::sphere) return b;
  if (const BodySpec* plate = find_plate(c)) return *plate;
  missing(c, "second body");
}

const BodySpec& plate_of(const Case& c) {
  const BodySpec* plate = find_plate(c);
  if (plate == nullptr) missing(c, "plate");
  return *plate;
}

// physics.md sec. 1: a plate has infinite radius.
double radius_of(const BodySpec& b) { return b.shape == Shape::plate ? infinity : b.radius; }

// physics.md sec. 1: a plate or a body that forces do not move has infinite mass.
double mass_of(const BodySpec& b) {
  return (b.shape == Shape::plate || b.motion != Motion::free) ? infinity : b.mass;
}

const Material& material_of(const Case& c, const BodySpec& b) {
  auto it = c.materials.find(b.material);
  if (it == c.materials.end()) missing(c, "material '" + b.material + "' for body " + b.name);
  return it->second;
}

// The pair values of physics.md sec. 1.
struct Pair {
  double effective_young, effective_radius, effective_mass;
  double restitution, friction, rolling_friction, spinning_friction, cohesion_force;
};

Pair pair_of(const Case& c, const BodySpec& i, const BodySpec& j) {
  const Material& a = material_of(c, i);
  const Material& b = material_of(c, j);
  Pair p{};
  // physics.md eqs. (9), (7), (8)
  p.effective_young = effective_young(a.young, a.poisson, b.young, b.poisson);
  p.effective_radius = effective_radius(radius_of(i), radius_of(j));
  p.effective_mass = effective_mass(mass_of(i), mass_of(j));
  // physics.md sec. 1: the minimum of the two materials' values
  p.restitution = std::min(a.restitution, b.restitution);
  p.friction = std::min(a.friction, b.friction);
  p.rolling_friction = std::min(a.rolling_friction, b.rolling_friction);
  p.spinning_friction = std::min(a.spinning_friction, b.spinning_friction);
  p.cohesion_force = std::min(cohesion_force(a.cohesion, p.effective_radius),
                              cohesion_force(b.cohesion, p.effective_radius));
  return p;
}

PairStiffness stiffness_of(const Case& c, const Pair& p) {
  return {p.effective_young, p.effective_radius, p.effective_mass, c.characteristic_velocity};
}

double gravity_of(const Case& c) { return c.gravity.norm(); }

Expectations predict_normal_impact(const Case& c) {
  const BodySpec& i = moving_body(c);
  const BodySpec& j = partner_of(c, i);
  const Pair p = pair_of(c, i, j);
  Expectations out;
  std::string note = "e' = e (physics.md eq. (68), sec. 7.3)";
  if (c.model == NormalModel::flores) note += "; Flores deviates below e = 0.8 by design";
  out["e_out"] = {p.restitution, note};
  if (c.model != NormalModel::hertz || p.restitution != 1.0) return out;
  // Relative impact speed along the line of centres (or the plate normal).
  const Vec3 line = j.shape == Shape::plate ? j.normal.normalized()
                                            : Vec3((j.position - i.position).normalized());
  const double impact_speed = std::abs((i.velocity - j.velocity).dot(line));
  if (impact_speed <= 0.0) return out;
  out["contact_time"] = {
      hertz_contact_time(p.effective_mass, p.effective_radius, p.effective_young, impact_speed),
      "Hertz contact time 2.87 (M^2/(R E*^2 v))^(1/5), k_n of physics.md eq. (17)"};
  out["max_overlap"] = {
      hertz_max_overlap(p.effective_mass, p.effective_radius, p.effective_young, impact_speed),
      "Hertz (15 M v^2 / (16 E* sqrt(R)))^(2/5), k_n of physics.md eq. (17)"};
  return out;
}

// Impact angle from the plate normal and the normal speed of the moving body.
struct Impact { double angle, normal_speed; };

Impact impact_of(const BodySpec& moving, const BodySpec& plate) {
  const Vec3 n = plate.normal.normalized();
  const double v_n = moving.velocity.dot(n);
  const double v_t = (moving.velocity - v_n * n).norm();
  return {std::atan2(v_t, std::abs(v_n)), std::abs(v_n)};
}

Expectations predict_oblique_impact(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const BodySpec& plate = plate_of(c);
  const Pair p = pair_of(c, sphere, plate);
  const Impact impact = impact_of(sphere, plate);
  Expectations out;
  if (impact.angle < threshold_angle(p.friction, p.restitution)) return out;
  out["omega_out"] = {spin_after(p.friction, p.restitution, impact.normal_speed, sphere.radius),
                      "|w'| = 5/2 mu (1+e) v_n / r (physics.md eq. (74)), phi >= phi_th"};
  out["e_t"] = {tangential_restitution(p.friction, p.restitution, impact.angle),
                "e_t = 1 - mu (1+e) / tan(phi) (physics.md eq. (75)), phi >= phi_th"};
  return out;
}

Expectations predict_sliding(const Case& c) {
  const BodySpec& box = moving_body(c);
  // Cohesion changes nothing here: the Coulomb limit acts on the net normal force (physics.md
  // sec. 3), which on a level plate carries the weight m g whatever the cohesion (the elastic force
  // grows by F_c to balance it).
  const Pair p = pair_of(c, box, plate_of(c));
  const double v0 = box.velocity.norm();
  const double g = gravity_of(c);
  return {{"distance", {sliding_distance(v0, p.friction, g), "d = v0^2/(2 mu g) (physics.md eq. (77))"}},
          {"stop_time", {sliding_stop_time(v0, p.friction, g), "t = v0/(mu g) (physics.md eq. (78))"}}};
}

Expectations predict_rolling(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const Pair p = pair_of(c, sphere, plate_of(c));
  if (p.cohesion_force != 0.0 || !sphere.angular_velocity.isZero(0.0)) return {};
  const RollingPrediction r =
      rolling(sphere.velocity.norm(), p.friction, p.rolling_friction, sphere.radius, sphere.mass,
              gravity_of(c), solid_sphere_inertia(sphere.mass, sphere.radius));
  const std::string rigid = "rigid sphere, I = 2/5 m r^2, constant M_r (physics.md sec. 7.6-7.7 closed form)";
  return {{"slip_end_time", {r.slip_end_time, "v = w r; " + rigid}},
          {"slip_end_speed", {r.slip_end_speed, "v = w r; " + rigid}},
          {"stop_time", {r.stop_time, rigid}},
          {"stop_distance", {r.stop_distance, rigid}},
          {"rolling_torque_mean", {r.rolling_torque, "M_r = mu_r r m g (physics.md eqs. (49), (79))"}},
          // The model's torque is constant while the sphere rolls: zero relative spread.
          {"rolling_torque_spread", {0.0, "constant M_r while rolling (Sunday et al. 2020, sec. 4.1.6)"}}};
}

Expectations predict_spinning(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const BodySpec& plate = plate_of(c);
  const Pair p = pair_of(c, sphere, plate);
  if (p.cohesion_force != 0.0) return {};
  const double normal_force = sphere.mass * gravity_of(c);
  const double overlap = static_overlap(c.model, normal_force, stiffness_of(c, p));
  // physics.md eq. (54): flat-plate contact radius, physics.md eq. (52)
  const double torque =
      spinning_torque(p.spinning_friction, flat_contact_radius(sphere.radius, overlap), normal_force);
  const double spin = std::abs(sphere.angular_velocity.dot(plate.normal.normalized()));
  const double inertia = solid_sphere_inertia(sphere.mass, sphere.radius);
  return {{"static_overlap", {overlap, "static overlap under m g, k_n of physics.md sec. 2"}},
          {"spin_torque_mean",
           {torque, "mu_t r_c m g, r_c = sqrt(2 r d - d^2) (physics.md eqs. (52), (54))"}},
          {"spin_stop_time", {spin_stop_time(inertia, spin, torque), "I w0 / (mu_t r_c m g) (physics.md sec. 7.7)"}},
          // The model's torque is constant while the sphere spins: zero relative spread.
          {"spin_torque_spread", {0.0, "constant M_t while spinning (Sunday et al. 2020, sec. 4.1.7)"}}};
}

Expectations predict_stack(const Case& c) {
  const BodySpec& plate = plate_of(c);
  const Vec3 up = plate.normal.normalized();
  std::vector<const BodySpec*> column;
  for (const auto& b : c.bodies)
    if (b.shape == Shape::sphere) column.push_back(&b);
  std::stable_sort(column.begin(), column.end(), [&](const BodySpec* a, const BodySpec* b) {
    return a->position.dot(up) < b->position.dot(up);
  });
  const double g = gravity_of(c);
  Expectations out;
  const BodySpec* lower = &plate;
  for (std::size_t k = 0; k < column.size(); ++k) {
    const BodySpec* upper = column[k];
    const Pair p = pair_of(c, *lower, *upper);
    if (p.cohesion_force != 0.0) return {};
    double mass_above = 0.0;  // the upper body and all spheres above it
    for (std::size_t j = k; j < column.size(); ++j) mass_above += column[j]->mass;
    out["overlap_" + lower->name + "_" + upper->name] = {
        static_overlap(c.model, mass_above * g, stiffness_of(c, p)),
        "static overlap under the weight above, k_n of physics.md sec. 2 (physics.md sec. 7.1)"};
    lower = upper;
  }
  out["lateral_drift_max"] = {0.0, "head-on contacts give no lateral force (physics.md sec. 7.1)"};
  out["spin_max"] = {0.0, "head-on contacts give no torque (physics.md sec. 7.1)"};
  return out;
}

Expectations predict_cohesion(const Case& c) {
  const BodySpec& hanging = moving_body(c);
  const Pair p = pair_of(c, hanging, partner_of(c, hanging));
  const double g = gravity_of(c);
  switch (cohesion_holds(p.cohesion_force, hanging.mass, g)) {
    case Hold::knife_edge:
      return {{"held", {nan, "knife edge, reported not asserted (physics.md sec. 7.2)"}}};
    case Hold::separates:
      return {{"held", {0.0, "separates: F_c <= m g (physics.md sec. 7.2)"}}};
    case Hold::holds:
      break;
  }
  return {{"held", {1.0, "holds: F_c > m g (physics.md sec. 7.2)"}},
          {"settled_elastic_force",
           {settled_elastic_force(p.cohesion_force, hanging.mass, g), "F_c - m g (physics.md sec. 7.2)"}},
          {"settled_net_force",
           {settled_net_force(hanging.mass, g), "elastic minus cohesion = -m g (physics.md sec. 7.2)"}}};
}

// A settled bed (physics.md sec. 8: the piling bed at rest, below 1e-9 J, before its gate opens). At rest the
// sum of the forces on the bed is zero, so its container carries its whole weight: the plates' force
// along up is M g. Walls that hold keep every sphere inside. The settle time, the packing and the
// coordination number have no closed form (they are compared between codes, not asserted here).
Expectations predict_settling(const Case&) {
  return {{"container_load_ratio", {1.0, "at rest the container carries the weight M g (Newton's first law; physics.md sec. 8)"}},
          {"escaped", {0.0, "the container's plates keep every sphere inside"}}};
}

}  // namespace

std::map<std::string, Expectation> predict(const Case& c) {
  switch (c.kind) {
    case TestKind::normal_impact: return predict_normal_impact(c);
    case TestKind::oblique_impact: return predict_oblique_impact(c);
    case TestKind::sliding: return predict_sliding(c);
    case TestKind::rolling: return predict_rolling(c);
    case TestKind::spinning: return predict_spinning(c);
    case TestKind::stack: return predict_stack(c);
    case TestKind::cohesion: return predict_cohesion(c);
    case TestKind::settling: return predict_settling(c);
  }
  return {};
}

std::map<std::string, Expectation> predict_sweep(const std::vector<Case>& cases_of_one_model) {
  if (cases_of_one_model.empty() || cases_of_one_model.front().kind != TestKind::oblique_impact) {
    return {};
  }
  double angle = nan;
  for (const Case& c : cases_of_one_model) {
    const BodySpec& sphere = moving_body(c);
    const Pair p = pair_of(c, sphere, plate_of(c));
    // physics.md eq. (73)
    const double this_angle = threshold_angle(p.friction, p.restitution);
    if (std::isnan(angle)) angle = this_angle;
    if (std::abs(this_angle - angle) > same_threshold_relative * angle) return {};
  }
  return {{"threshold_angle_deg",
           {angle * degrees_per_radian,
            "phi_th = atan(7/2 mu (1+e)) (physics.md eq. (73)), rigid limit; a compliant "
            "tangential spring reaches full sliding earlier (physics.md sec. 7.4)"}}};
}

}  // namespace demcheck::analytic
