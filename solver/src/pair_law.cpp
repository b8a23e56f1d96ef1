#include "demcheck/solver/pair_law.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "demcheck/solver/cohesion_models.h"
#include "demcheck/solver/damping_models.h"
#include "demcheck/solver/normal_models.h"
#include "demcheck/solver/rolling_models.h"
#include "demcheck/solver/spinning_models.h"
#include "demcheck/solver/tangential_models.h"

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

// physics.md eq. (71): t_c = C (M^2/(R E*^2 v))^(1/5), C = 2 (2/5) B(2/5, 1/2) (15/16)^(2/5) = 2.8682657
// (the paper's 2.87 is rounded).
const double kHertzContactTimeCoefficient =
    2.0 * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) * std::pow(15.0 / 16.0, 0.4);

// Every sub-model of the pair declares whether it acts beyond contact (sub_model.h). This solver finds
// a contact where two bodies overlap, so a law that pulls at a gap is refused once, here, instead of
// being cut off at contact without a word.
void refuse_beyond_contact(const Body& i, const Body& j, NormalModel model) {
  const auto refuse = [](const Needs& needs, const auto& what) {
    if (needs.acts_beyond_contact)
      throw std::invalid_argument("solver: " + what() +
                                  " acts beyond contact; contacts are found only where bodies overlap");
  };
  const auto quoted = [](std::string_view name) { return "\"" + std::string(name) + "\""; };
  refuse(normal_model(model).needs, [&] { return "the normal model " + quoted(normal_model(model).name); });
  refuse(damping_model(model).needs, [&] { return "the dashpot of " + quoted(damping_model(model).name); });
  refuse(tangential_model(model).needs,
         [&] { return "the tangential law of " + quoted(tangential_model(model).name); });
  for (const Body* body : {&i, &j}) {
    const CohesionModelEntry& cohesion = cohesion_model(body->material.cohesion.model);
    refuse(cohesion.needs, [&] { return "the cohesion model " + quoted(cohesion.name) + " of '" + body->name + "'"; });
  }
  refuse(kRollingModel.needs, [] { return std::string("the rolling resistance"); });
  refuse(kSpinningModel.needs, [] { return std::string("the spinning resistance"); });
}

}  // namespace

ContactLaw build_contact_law(NormalModel model, const PairProperties& pair) {
  const NormalModelEntry& normal = normal_model(model);
  const DampingModelEntry& damping = damping_model(model);
  ContactLaw law;
  law.normal.stiffness = normal.stiffness(pair);
  law.normal.damping = damping.coefficient(pair, law.normal.stiffness);
  law.normal.elastic_exponent = normal.elastic_exponent;
  law.normal.damping_exponent = damping.exponent;
  law.normal.damping_divided_by_impact_speed = divides_by_impact_speed(damping);
  law.tangential = tangential_model(model).build(pair, law.normal);
  return law;
}

PairCoefficients mix(const Material& a, const Material& b, double radius_eff) {
  PairCoefficients p;
  p.restitution = kRestitution.mixing(a, b);
  p.friction = kFriction.mixing(a, b);
  p.rolling_friction = kRollingFriction.mixing(a, b);
  p.spinning_friction = kSpinningFriction.mixing(a, b);
  p.cohesion_force = pair_cohesion_force(a.cohesion, b.cohesion, radius_eff);
  return p;
}

// physics.md eqs. (58), (60), (61): the stiffest the pair can be, undamped (damping lengthens a
// contact and would hide a step too coarse for its spring), at the fastest impact (a Hertz contact
// is shorter the faster it is hit).
double contact_time(const PairLaw& pair, NormalModel model, double impact_speed) {
  const PairProperties& p = pair.properties;
  if (model == NormalModel::hooke) return kPi * std::sqrt(p.mass_eff / pair.law.normal.stiffness);
  const double speed = std::max(impact_speed, p.characteristic_velocity);
  return kHertzContactTimeCoefficient *
         std::pow(p.mass_eff * p.mass_eff / (p.radius_eff * p.young_eff * p.young_eff * speed), 0.2);
}

PairLaw make_pair_law(const Body& i, const Body& j, const Settings& settings) {
  PairLaw pair;
  const bool plate_pair = j.shape == Shape::plate && i.shape != Shape::plate;
  const bool sphere_pair = i.shape == Shape::sphere && j.shape == Shape::sphere;
  if ((i.shape == Shape::box && j.shape == Shape::sphere) || (i.shape == Shape::box && j.shape == Shape::box))
    throw std::invalid_argument("solver: box '" + i.name + "' can only touch plates, not '" + j.name + "'");
  pair.can_touch = plate_pair || sphere_pair;
  if (!pair.can_touch) return pair;
  refuse_beyond_contact(i, j, settings.model);
  pair.properties.young_eff = effective_young(i.material, j.material);
  pair.properties.shear_eff = effective_shear(i.material, j.material);
  pair.properties.radius_eff = effective_radius(contact_radius_of(i), contact_radius_of(j));
  pair.coefficients = mix(i.material, j.material, pair.properties.radius_eff);
  pair.properties.mass_eff = effective_mass(response_mass(i), response_mass(j));
  if (!std::isfinite(pair.properties.mass_eff)) pair.properties.mass_eff = i.mass;  // two immovable bodies
  pair.properties.restitution = pair.coefficients.restitution;
  pair.properties.characteristic_velocity = settings.characteristic_velocity;
  pair.law = build_contact_law(settings.model, pair.properties);
  return pair;
}

}  // namespace demcheck::solver
