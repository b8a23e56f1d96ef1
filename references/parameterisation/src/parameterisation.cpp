#include "demcheck/parameterisation/parameterisation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace demcheck::parameterisation {
namespace {

constexpr double pi = std::numbers::pi;
// e below this uses ln(eps): the double machine epsilon, as Chrono does.
constexpr double restitution_floor = std::numeric_limits<double>::epsilon();
// sqrt(5/6), the Hertz-type damping's factor.
const double sqrt_five_sixths = std::sqrt(5.0 / 6.0);

double log_restitution(double restitution) { return std::log(std::max(restitution, restitution_floor)); }

}  // namespace

// physics.md sec. 1
double effective_radius(double r_i, double r_j) { return 1.0 / (1.0 / r_i + 1.0 / r_j); }

// physics.md sec. 1
double effective_mass(double m_i, double m_j) { return 1.0 / (1.0 / m_i + 1.0 / m_j); }

// physics.md sec. 1: E* = ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)^-1
double effective_young(double young_i, double poisson_i, double young_j, double poisson_j) {
  return 1.0 / ((1.0 - poisson_i * poisson_i) / young_i + (1.0 - poisson_j * poisson_j) / young_j);
}

// physics.md sec. 1, Mindlin: G* = (2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j)^-1
double effective_shear(double young_i, double poisson_i, double young_j, double poisson_j) {
  const double compliance_i = 2.0 * (2.0 - poisson_i) * (1.0 + poisson_i) / young_i;
  const double compliance_j = 2.0 * (2.0 - poisson_j) * (1.0 + poisson_j) / young_j;
  return 1.0 / (compliance_i + compliance_j);
}

MixedCoefficients mixed_coefficients(const Material& a, const Material& b) {
  MixedCoefficients m;
  m.restitution = std::min(a.restitution, b.restitution);
  m.friction = std::min(a.friction, b.friction);
  m.rolling_friction = std::min(a.rolling_friction, b.rolling_friction);
  m.spinning_friction = std::min(a.spinning_friction, b.spinning_friction);
  return m;
}

// physics.md sec. 4: constant, DMT, Perko
double cohesion_force(const Cohesion& cohesion, double effective_radius) {
  switch (cohesion.model) {
    case CohesionModel::none: return 0.0;
    case CohesionModel::constant: return cohesion.constant_force;
    case CohesionModel::dmt: return cohesion.dmt_coefficient * std::sqrt(effective_radius);
    case CohesionModel::perko: {
      const double c3 =
          cohesion.hamaker * cohesion.cleanliness * cohesion.cleanliness / (48.0 * cohesion.separation * cohesion.separation);
      return c3 * effective_radius;
    }
  }
  throw std::invalid_argument("cohesion_force: unknown cohesion model");
}

double pair_cohesion_force(const Material& a, const Material& b, double effective_radius) {
  return std::min(cohesion_force(a.cohesion, effective_radius), cohesion_force(b.cohesion, effective_radius));
}

// physics.md sec. 2, Hooke stiffness
double hooke_stiffness(double effective_young, double effective_radius, double effective_mass,
                       double characteristic_velocity) {
  const double e_sqrt_r = effective_young * std::sqrt(effective_radius);
  const double v2 = characteristic_velocity * characteristic_velocity;
  return 16.0 / 15.0 * e_sqrt_r * std::pow(15.0 * effective_mass * v2 / (16.0 * e_sqrt_r), 0.2);
}

// physics.md sec. 2, Hooke damping
double hooke_damping(double effective_mass, double normal_stiffness, double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double ratio = pi / log_restitution(restitution);
  return std::sqrt(4.0 * effective_mass * normal_stiffness / (1.0 + ratio * ratio));
}

// physics.md sec. 2, Hertz stiffness
double hertz_stiffness(double effective_young, double effective_radius) {
  return 4.0 / 3.0 * effective_young * std::sqrt(effective_radius);
}

double hertz_damping_factor(double restitution) {
  const double log_e = log_restitution(restitution);
  return -2.0 * log_e / std::sqrt(log_e * log_e + pi * pi) * sqrt_five_sixths;
}

// physics.md sec. 2, Hertz damping: g_n = factor(e) sqrt(3/2 M k_n)
double hertz_damping(double effective_mass, double normal_stiffness, double restitution) {
  return hertz_damping_factor(restitution) * std::sqrt(1.5 * effective_mass * normal_stiffness);
}

// physics.md sec. 3, Mindlin stiffness
double mindlin_stiffness(double effective_shear, double effective_radius) {
  return 8.0 * effective_shear * std::sqrt(effective_radius);
}

// physics.md sec. 3, Mindlin damping: g_t = factor(e) sqrt(M k_t)
double mindlin_damping(double effective_mass, double tangential_stiffness, double restitution) {
  return hertz_damping_factor(restitution) * std::sqrt(effective_mass * tangential_stiffness);
}

double normal_stiffness(NormalModel model, const PairStiffness& pair) {
  switch (model) {
    case NormalModel::hooke:
      return hooke_stiffness(pair.effective_young, pair.effective_radius, pair.effective_mass,
                             pair.characteristic_velocity);
    case NormalModel::hertz:
    case NormalModel::flores:
      return hertz_stiffness(pair.effective_young, pair.effective_radius);
  }
  throw std::invalid_argument("normal_stiffness: unknown normal model");
}

// At rest: Hooke k_n d = F; Hertz and Flores k_n d^(3/2) = F (the dissipative terms vanish with v_n).
double static_overlap(NormalModel model, double load, const PairStiffness& pair) {
  const double k_n = normal_stiffness(model, pair);
  if (model == NormalModel::hooke) return load / k_n;
  return std::pow(load / k_n, 2.0 / 3.0);
}

// physics.md sec. 5: r_c = sqrt(2 r d - d^2) against a plate
double flat_contact_radius(double radius, double overlap) {
  return std::sqrt(2.0 * radius * overlap - overlap * overlap);
}

// physics.md eq. (53): the circle where the two spheres' surfaces intersect, at x_c from i's centre.
double sphere_contact_radius(double radius_i, double radius_j, double overlap) {
  const double distance = radius_i + radius_j - overlap;
  const double x_c = (radius_i * radius_i - radius_j * radius_j) / (2.0 * distance) + 0.5 * distance;
  return std::sqrt(std::max(0.0, radius_i * radius_i - x_c * x_c));
}

double contact_radius_of(const BodySpec& b) {
  switch (b.shape) {
    case Shape::sphere: return b.radius;
    case Shape::box: return b.corner_radius;
    case Shape::plate: return infinity;
  }
  return infinity;
}

double response_mass_of(const BodySpec& b) {
  return (b.shape == Shape::plate || b.motion != Motion::free) ? infinity : b.mass;
}

Pair pair_of(const Case& c, const BodySpec& i, const BodySpec& j) {
  auto material = [&c](const BodySpec& b) -> const Material& {
    const auto it = c.materials.find(b.material);
    if (it == c.materials.end())
      throw std::invalid_argument("body '" + b.name + "' names material '" + b.material + "', which the case lacks");
    return it->second;
  };
  const Material& a = material(i);
  const Material& b = material(j);
  Pair p;
  p.effective_young = effective_young(a.young, a.poisson, b.young, b.poisson);
  p.effective_shear = effective_shear(a.young, a.poisson, b.young, b.poisson);
  p.effective_radius = effective_radius(contact_radius_of(i), contact_radius_of(j));
  p.effective_mass = effective_mass(response_mass_of(i), response_mass_of(j));
  if (!std::isfinite(p.effective_mass)) p.effective_mass = i.mass;  // two immovable bodies
  p.mixed = mixed_coefficients(a, b);
  p.cohesion_force = pair_cohesion_force(a, b, p.effective_radius);
  return p;
}

namespace {
// e from the damping ratio of a linear oscillator (physics.md eq. (16)).
double restitution_of_ratio(double ratio) {
  if (!(ratio < 1.0)) return 0.0;
  return std::exp(-pi * ratio / std::sqrt(1.0 - ratio * ratio));
}
}  // namespace

double hooke_restitution(double effective_mass, double normal_stiffness, double normal_damping) {
  return restitution_of_ratio(normal_damping / std::sqrt(4.0 * effective_mass * normal_stiffness));
}

double hertz_restitution(double effective_mass, double normal_stiffness, double normal_damping) {
  return restitution_of_ratio(normal_damping / std::sqrt(5.0 * effective_mass * normal_stiffness));
}

double flores_restitution(double normal_stiffness, double damping_factor) {
  return 1.0 / (1.0 + 5.0 * damping_factor / (8.0 * normal_stiffness));
}

}  // namespace demcheck::parameterisation
