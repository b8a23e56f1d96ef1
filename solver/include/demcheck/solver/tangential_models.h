// The tangential springs and dashpots (physics.md sec. 3.1): each normal model has its own, so the
// entries are named by kNormalModelNames. Every one keeps the tangential displacement delta_t; under
// run.tangential = "onestep" it is rebuilt each step instead of carried (physics.md sec. 3.2).
#pragma once

#include <array>
#include <span>

#include "demcheck/solver/damping_models.h"
#include "demcheck/solver/material.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/sub_model.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {

// mu_s bounds the force (physics.md eq. (33)): the smaller of the two (physics.md eq. (11)).
inline constexpr MaterialParameter kFriction{"friction", &Material::friction, "mu_s", "-", Domain::non_negative,
                                             smaller<&Material::friction>};

// Hooke's spring and dashpot are the normal ones (k_t = k_n, g_t = g_n): of a material it reads
// only mu_s besides what the normal model reads.
inline constexpr std::array<MaterialParameter, 1> kLinearTangentialParameters{{kFriction}};
// Mindlin's spring reads E and nu through G* (physics.md eq. (10)), its dashpot e (eq. (30)).
inline constexpr std::array<MaterialParameter, 4> kMindlinParameters{{
    kFriction,
    {"young", &Material::young, "E", "Pa", Domain::positive, effective_shear},
    {"poisson", &Material::poisson, "nu", "-", Domain::poisson_ratio, effective_shear},
    kRestitution,
}};

struct TangentialModelEntry {
  std::string_view name;  // the normal model's word in kNormalModelNames
  NormalModel model;
  std::span<const MaterialParameter> parameters;
  TangentialParameters (*build)(const PairProperties&, const NormalParameters&);  // k_t, g_t, s, q
  Needs needs;
};

inline TangentialParameters linear_tangential_of(const PairProperties&, const NormalParameters& normal) {
  return hooke_tangential(normal);
}
inline TangentialParameters mindlin_tangential_of(const PairProperties& p, const NormalParameters&) {
  return mindlin_tangential(p.shear_eff, p.radius_eff, p.mass_eff, p.restitution);
}

inline constexpr Needs kKeepsTangentialDisplacement{.acts_beyond_contact = false,
                                                   .history = ContactHistory::tangential_displacement};

inline constexpr std::array<TangentialModelEntry, 3> kTangentialModels{{
    {.name = name_of(kNormalModelNames, NormalModel::hooke),  // physics.md eq. (28)
     .model = NormalModel::hooke,
     .parameters = kLinearTangentialParameters,
     .build = linear_tangential_of,
     .needs = kKeepsTangentialDisplacement},
    {.name = name_of(kNormalModelNames, NormalModel::hertz),  // physics.md eqs. (29), (30)
     .model = NormalModel::hertz,
     .parameters = kMindlinParameters,
     .build = mindlin_tangential_of,
     .needs = kKeepsTangentialDisplacement},
    {.name = name_of(kNormalModelNames, NormalModel::flores),  // as hertz
     .model = NormalModel::flores,
     .parameters = kMindlinParameters,
     .build = mindlin_tangential_of,
     .needs = kKeepsTangentialDisplacement},
}};
static_assert(covers(kTangentialModels, kNormalModelNames));

inline const TangentialModelEntry& tangential_model(NormalModel model) { return entry_of(kTangentialModels, model); }

}  // namespace demcheck::solver
