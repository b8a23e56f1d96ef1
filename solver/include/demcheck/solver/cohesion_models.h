// The cohesion laws (physics.md sec. 4), one entry per name of kCohesionModelNames, and the cohesion
// of a pair of materials. Each law depends only on the pair's R, so a pair's F_c is a constant of its
// pair law, computed at setup.
#pragma once

#include <algorithm>
#include <array>
#include <span>

#include "demcheck/solver/cohesion.h"
#include "demcheck/solver/sub_model.h"

namespace demcheck::solver {

struct CohesionModelEntry {
  std::string_view name;  // its word in kCohesionModelNames
  CohesionModel model;
  std::span<const CohesionParameter> parameters;  // the keys of [materials.NAME.cohesion] besides model
  // One material's F_c at the pair's R [N]; a pair takes the smaller of its two materials' forces
  // (pair_cohesion_force, below), whichever laws they name.
  double (*force)(const Cohesion&, double radius_eff);
  Needs needs;
};

inline constexpr std::array<CohesionParameter, 1> kConstantCohesionParameters{{
    {"force", &Cohesion::constant_force, "C_1", "N", Domain::non_negative},
}};
inline constexpr std::array<CohesionParameter, 1> kDmtCohesionParameters{{
    {"coefficient", &Cohesion::dmt_coefficient, "C_2", "N m^-1/2", Domain::non_negative},
}};
inline constexpr std::array<CohesionParameter, 3> kPerkoCohesionParameters{{
    {"hamaker", &Cohesion::hamaker, "A", "J", Domain::positive},
    {"cleanliness", &Cohesion::cleanliness, "S", "-", Domain::unit_interval},
    {"separation", &Cohesion::separation, "Omega", "m", Domain::positive},
}};

inline constexpr std::array<CohesionModelEntry, 4> kCohesionModels{{
    {.name = name_of(kCohesionModelNames, CohesionModel::none),
     .model = CohesionModel::none,
     .parameters = {},
     .force = no_cohesion,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kCohesionModelNames, CohesionModel::constant),
     .model = CohesionModel::constant,
     .parameters = kConstantCohesionParameters,
     .force = constant_cohesion,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kCohesionModelNames, CohesionModel::dmt),
     .model = CohesionModel::dmt,
     .parameters = kDmtCohesionParameters,
     .force = dmt_cohesion,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kCohesionModelNames, CohesionModel::perko),
     .model = CohesionModel::perko,
     .parameters = kPerkoCohesionParameters,
     .force = perko_cohesion,
     .needs = kAtContactWithoutHistory},
}};
static_assert(covers(kCohesionModels, kCohesionModelNames));

inline const CohesionModelEntry& cohesion_model(CohesionModel model) { return entry_of(kCohesionModels, model); }

// One material's F_c at the pair's R, by its law.
inline double cohesion_force(const Cohesion& c, double radius_eff) {
  return cohesion_model(c.model).force(c, radius_eff);
}

// The mixing of every law: a pair's F_c = min(F_a(R), F_b(R)), each material's law evaluated at the
// pair's R (physics.md sec. 4.3). A bond is as strong as its weaker side. The rule compares forces,
// so it is defined for any two laws (a constant and a DMT material still cohere), one side without
// cohesion gives none, and when both materials name the same law and differ in one parameter it is
// the minimum of that parameter. A minimum taken parameter by parameter would have no meaning across
// two laws, and within Perko it can fall below both sides (the weaker A of one material with the
// weaker S of the other). The closed forms and references/parameterisation use the same rule.
inline double pair_cohesion_force(const Cohesion& a, const Cohesion& b, double radius_eff) {
  return std::min(cohesion_force(a, radius_eff), cohesion_force(b, radius_eff));
}

}  // namespace demcheck::solver
