#include "demcheck/solver/pair_law.h"

#include <cmath>
#include <stdexcept>

namespace demcheck::solver {

namespace {

// A fixed, prescribed or plate body does not respond to forces: infinite mass in M.
double response_mass(const Body& b) { return moves_freely(b) ? b.mass : kInfinity; }

double contact_radius_of(const Body& b) {
  switch (b.shape) {
    case Shape::sphere: return b.radius;
    case Shape::box: return b.corner_radius;
    case Shape::plate: return kInfinity;
  }
  return kInfinity;
}

constexpr double kHertzContactTimeCoefficient = 2.87;  // t_c = 2.87 (M^2/(R E*^2 v))^(1/5)
constexpr double kPi = 3.14159265358979323846;

}  // namespace

double contact_time(const PairLaw& pair, NormalModel model) {
  const PairProperties& p = pair.properties;
  if (model == NormalModel::hooke) {
    const double k = pair.law.normal.stiffness;
    const double xi = pair.law.normal.damping / std::sqrt(4.0 * p.mass_eff * k);
    return xi < 1.0 ? kPi * std::sqrt(p.mass_eff / (k * (1.0 - xi * xi))) : kInfinity;
  }
  return kHertzContactTimeCoefficient *
         std::pow(p.mass_eff * p.mass_eff / (p.radius_eff * p.young_eff * p.young_eff * p.characteristic_velocity),
                  0.2);
}

PairLaw make_pair_law(const Body& i, const Body& j, const Settings& settings) {
  PairLaw pair;
  const bool plate_pair = j.shape == Shape::plate && i.shape != Shape::plate;
  const bool sphere_pair = i.shape == Shape::sphere && j.shape == Shape::sphere;
  if ((i.shape == Shape::box && j.shape == Shape::sphere) || (i.shape == Shape::box && j.shape == Shape::box))
    throw std::invalid_argument("solver: box '" + i.name + "' can only touch plates, not '" + j.name + "'");
  pair.can_touch = plate_pair || sphere_pair;
  if (!pair.can_touch) return pair;
  pair.coefficients = mix(i.material, j.material);
  pair.properties.young_eff = effective_young(i.material, j.material);
  pair.properties.shear_eff = effective_shear(i.material, j.material);
  pair.properties.radius_eff = effective_radius(contact_radius_of(i), contact_radius_of(j));
  pair.properties.mass_eff = effective_mass(response_mass(i), response_mass(j));
  if (!std::isfinite(pair.properties.mass_eff)) pair.properties.mass_eff = i.mass;  // two immovable bodies
  pair.properties.restitution = pair.coefficients.restitution;
  pair.properties.characteristic_velocity = settings.characteristic_velocity;
  pair.law = build_contact_law(settings.model, pair.properties);
  return pair;
}

}  // namespace demcheck::solver
