// The normal models (physics.md sec. 2), one entry per name of kNormalModelNames: the elastic part
// k_n delta^p of each. A normal model also picks its dashpot (damping_models.h) and its tangential
// spring (tangential_models.h), as the table of physics.md sec. 2.1 does; each of those registries
// has one entry per normal model under the same name.
#pragma once

#include <array>
#include <span>

#include "demcheck/solver/material.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/sub_model.h"

namespace demcheck::solver {

// E and nu enter a pair as E* (physics.md eq. (9)).
inline constexpr std::array<MaterialParameter, 2> kElasticParameters{{
    {"young", &Material::young, "E", "Pa", Domain::positive, effective_young},
    {"poisson", &Material::poisson, "nu", "-", Domain::poisson_ratio, effective_young},
}};

struct NormalModelEntry {
  std::string_view name;                          // its word in kNormalModelNames
  NormalModel model;
  std::span<const MaterialParameter> parameters;  // what it reads of each material
  double (*stiffness)(const PairProperties&);     // k_n [N/m^p]
  double elastic_exponent;                        // p
  Needs needs;
};

inline double hooke_stiffness_of(const PairProperties& p) {
  return hooke_stiffness(p.young_eff, p.radius_eff, p.mass_eff, p.characteristic_velocity);
}
inline double hertz_stiffness_of(const PairProperties& p) { return hertz_stiffness(p.young_eff, p.radius_eff); }

inline constexpr std::array<NormalModelEntry, 3> kNormalModels{{
    {.name = name_of(kNormalModelNames, NormalModel::hooke),
     .model = NormalModel::hooke,
     .parameters = kElasticParameters,
     .stiffness = hooke_stiffness_of,
     .elastic_exponent = 1.0,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kNormalModelNames, NormalModel::hertz),
     .model = NormalModel::hertz,
     .parameters = kElasticParameters,
     .stiffness = hertz_stiffness_of,
     .elastic_exponent = 1.5,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kNormalModelNames, NormalModel::flores),
     .model = NormalModel::flores,
     .parameters = kElasticParameters,
     .stiffness = hertz_stiffness_of,
     .elastic_exponent = 1.5,
     .needs = kAtContactWithoutHistory},
}};
static_assert(covers(kNormalModels, kNormalModelNames));

inline const NormalModelEntry& normal_model(NormalModel model) { return entry_of(kNormalModels, model); }

}  // namespace demcheck::solver
