#include "demcheck/analytic/case_values.h"

#include <algorithm>
#include <stdexcept>

namespace demcheck::analytic {
namespace {

[[noreturn]] void missing(const Case& c, const std::string& what) {
  throw std::invalid_argument("predict: case '" + c.label + "' of " + c.test + " has no " + what);
}

const BodySpec* find_plate(const Case& c) {
  for (const auto& b : c.bodies)
    if (b.shape == Shape::plate) return &b;
  return nullptr;
}

// docs/physics.md sec. 1.3: a plate has infinite radius.
double radius_of(const BodySpec& b) { return b.shape == Shape::plate ? infinity : b.radius; }

// docs/physics.md sec. 1.3: a plate or a body that forces do not move has infinite mass.
double mass_of(const BodySpec& b) {
  return (b.shape == Shape::plate || b.motion != Motion::free) ? infinity : b.mass;
}

const Material& material_of(const Case& c, const BodySpec& b) {
  auto it = c.materials.find(b.material);
  if (it == c.materials.end()) missing(c, "material '" + b.material + "' for body " + b.name);
  return it->second;
}

}  // namespace

const BodySpec& moving_body(const Case& c) {
  for (const auto& b : c.bodies)
    if (b.motion == Motion::free) return b;
  missing(c, "free body");
}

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

Pair pair_of(const Case& c, const BodySpec& i, const BodySpec& j) {
  const Material& a = material_of(c, i);
  const Material& b = material_of(c, j);
  Pair p{};
  // docs/physics.md sec. 1.3, eqs. 7-9
  p.effective_young = effective_young(a.young, a.poisson, b.young, b.poisson);
  p.effective_radius = effective_radius(radius_of(i), radius_of(j));
  p.effective_mass = effective_mass(mass_of(i), mass_of(j));
  // docs/physics.md sec. 1.4, eq. 11: the minimum of the two materials' values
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

double flores_reference_speed(const Case& c, double impact_speed) {
  if (c.flores_impact_speed == FloresImpactSpeed::floored_at_vc)
    return std::max(impact_speed, c.characteristic_velocity);
  return impact_speed < c.flores_rest_speed ? c.characteristic_velocity : impact_speed;
}

int resting_contact_points(const BodySpec& body) { return body.shape == Shape::box ? 4 : 1; }

}  // namespace demcheck::analytic
