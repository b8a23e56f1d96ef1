// Per-pair coefficients handed to Bullet, and why a case cannot be expressed.
#include <algorithm>
#include <cmath>
#include <limits>

#include "demcheck/bullet/bullet.h"
#include "demcheck/parameterisation/parameterisation.h"

namespace demcheck::bullet {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool is_plate(const BodySpec& b) { return b.shape == Shape::plate; }

// The radius that sets a body's rolling lever arm: a sphere's radius, a box's corner radius.
double lever_radius(const BodySpec& b) {
  switch (b.shape) {
    case Shape::sphere: return b.radius;
    case Shape::box: return b.corner_radius;
    case Shape::plate: return kInfinity;
  }
  return kInfinity;
}

}  // namespace

double static_overlap_on_plate(const Case& c, int body, int plate) {
  const BodySpec& sphere = c.bodies[static_cast<std::size_t>(body)];
  const Material& ms = c.materials.at(sphere.material);
  const Material& mp = c.materials.at(c.bodies[static_cast<std::size_t>(plate)].material);
  const double young = parameterisation::effective_young(ms.young, ms.poisson, mp.young, mp.poisson);
  const double radius = sphere.radius;  // R = r_i against a plate (physics.md sec. 1)
  const double mass = sphere.mass;      // M = m_i against a plate
  const double load = mass * c.gravity.norm();
  // Hooke d = F / k_n; Hertz and Flores share k_n = 4/3 E* sqrt(R), static F = k_n d^(3/2).
  return parameterisation::static_overlap(c.model, load, {young, radius, mass, c.characteristic_velocity});
}

PairCoefficients pair_coefficients(const Case& c, int a, int b) {
  const BodySpec& body_a = c.bodies[static_cast<std::size_t>(a)];
  const BodySpec& body_b = c.bodies[static_cast<std::size_t>(b)];
  const Material& ma = c.materials.at(body_a.material);
  const Material& mb = c.materials.at(body_b.material);
  PairCoefficients p;
  // physics.md sec. 1: a pair's friction, restitution (and rolling, spinning coefficients) are the minimum of
  // the two materials' values (Chrono's rule).
  const parameterisation::MixedCoefficients mixed = parameterisation::mixed_coefficients(ma, mb);
  p.restitution = mixed.restitution;
  p.friction = mixed.friction;
  // physics.md eq. (49): |M_r| = mu_r r_i |F_n|; Bullet applies one torque to both bodies, so the lever is the
  // smaller radius (r_i for a plate contact and for equal spheres).
  const double rolling = mixed.rolling_friction;
  const double lever = std::min(lever_radius(body_a), lever_radius(body_b));
  p.rolling_length = rolling > 0.0 ? rolling * lever : 0.0;
  // physics.md eq. (52): |M_t| = mu_t r_c |F_n|. A rigid contact has no contact radius; against a plate, r_c is
  // taken at the normal model's static overlap (the one the closed form of test 7 uses), so
  // Bullet's torque matches mu_t r_c m g. Other pairs are refused (unavailable_reason).
  const double spinning = mixed.spinning_friction;
  if (spinning > 0.0 && (is_plate(body_a) || is_plate(body_b))) {
    const int body = is_plate(body_a) ? b : a;
    const int plate = is_plate(body_a) ? a : b;
    const double overlap = static_overlap_on_plate(c, body, plate);
    const double radius = c.bodies[static_cast<std::size_t>(body)].radius;
    p.spinning_length = spinning * std::sqrt(std::max(0.0, 2.0 * radius * overlap - overlap * overlap));
  }
  // Bullet adds its spinning row only when the combined rolling friction is > 0.
  if (p.spinning_length > 0.0 && p.rolling_length == 0.0) p.rolling_length = kSpinEnablingRollingLength;
  return p;
}

std::vector<GivenParameter> given_parameters(const Case& c) {
  std::vector<GivenParameter> given;
  for (const ContactType& type : contact_types(c)) {
    const int i = static_cast<int>(type.i), j = static_cast<int>(type.j);
    const PairCoefficients p = pair_coefficients(c, i, j);
    auto add = [&](const std::string& name, const std::string& keyword, double value, const std::string& unit,
                   double normalised) {
      given.push_back({type.name, name, keyword, value, unit, normalised, given_definition(name, c.model)});
    };
    // A rigid contact: no stiffness, no dashpot; the restitution is Bullet's own, below eps counted as
    // eps as the common definition does (physics.md eq. (23)), so that e = 0 reads as the solver's e = 0.
    add("e_n", "btManifoldPoint::m_combinedRestitution", p.restitution, "-",
        std::max(p.restitution, std::numeric_limits<double>::epsilon()));
    add("mu_s", "btManifoldPoint::m_combinedFriction", p.friction, "-", p.friction);
    const BodySpec& bi = c.bodies[type.i];
    const BodySpec& bj = c.bodies[type.j];
    if (p.rolling_length > 0.0)
      add("mu_r", "btManifoldPoint::m_combinedRollingFriction", p.rolling_length, "m",
          p.rolling_length / std::min(lever_radius(bi), lever_radius(bj)));
    if (p.spinning_length > 0.0 && is_plate(bj)) {
      const double overlap = static_overlap_on_plate(c, i, j);
      const double contact_radius = std::sqrt(std::max(0.0, 2.0 * bi.radius * overlap - overlap * overlap));
      add("mu_t", "btManifoldPoint::m_combinedSpinningFriction", p.spinning_length, "m",
          p.spinning_length / contact_radius);
    }
  }
  return given;
}

std::string unavailable_reason(const Case& c) {
  if (c.container)  // a many-body bed (its kind declares it)
    return "a settling bed is not mapped to Bullet: the adapter steps its rigid world at the DEM time step, and "
           "its 0.6 s run of the 255-body bed of harness/scenarios/8_settling.toml had not ended after 11 minutes (the solver settles it in 4 s)";
  for (const auto& [name, m] : c.materials)
    if (m.cohesion.model != CohesionModel::none)
      return "Bullet has no cohesion (material '" + name + "' has a cohesion law): a rigid contact cannot attract";
  for (const BodySpec& b : c.bodies)
    if (b.motion == Motion::prescribed)
      return "prescribed motion (body '" + b.name + "') is not implemented in the Bullet adapter";
  for (std::size_t a = 0; a < c.bodies.size(); ++a) {
    for (std::size_t b = a + 1; b < c.bodies.size(); ++b) {
      const Material& ma = c.materials.at(c.bodies[a].material);
      const Material& mb = c.materials.at(c.bodies[b].material);
      if (std::min(ma.spinning_friction, mb.spinning_friction) <= 0.0) continue;
      const BodySpec* plate = is_plate(c.bodies[a]) ? &c.bodies[a] : is_plate(c.bodies[b]) ? &c.bodies[b] : nullptr;
      const BodySpec& other = plate == &c.bodies[a] ? c.bodies[b] : c.bodies[a];
      if (plate == nullptr || other.shape != Shape::sphere)
        return "Bullet's spinning friction is a length (mu_t r_c); the adapter derives r_c only for a sphere on a plate";
      if (c.gravity.norm() == 0.0)
        return "Bullet's spinning friction is a length (mu_t r_c); without gravity there is no static overlap to take r_c from";
    }
  }
  return "";
}

}  // namespace demcheck::bullet
