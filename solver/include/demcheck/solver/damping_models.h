// The dashpots of the normal force (physics.md sec. 2.1-2.4): each normal model has its own, so the
// entries are named by kNormalModelNames. An entry gives the coefficient c and the exponent q of
// -c delta^q v_n. A dashpot that keeps the contact's impact speed v_o divides c by it (Flores,
// physics.md eq. (21)).
#pragma once

#include <array>
#include <span>

#include "demcheck/solver/damping.h"
#include "demcheck/solver/material.h"
#include "demcheck/solver/sub_model.h"

namespace demcheck::solver {

// e: the smaller of the two (physics.md eq. (11)).
inline constexpr MaterialParameter kRestitution{"restitution", &Material::restitution, "e", "-",
                                                Domain::unit_interval, smaller<&Material::restitution>};
inline constexpr std::array<MaterialParameter, 1> kRestitutionParameters{{kRestitution}};

struct DampingModelEntry {
  std::string_view name;  // the normal model's word in kNormalModelNames
  NormalModel model;
  std::span<const MaterialParameter> parameters;
  double (*coefficient)(const PairProperties&, double normal_stiffness);  // c
  double exponent;                                                        // q
  Needs needs;
};

constexpr bool divides_by_impact_speed(const DampingModelEntry& d) {
  return d.needs.history == ContactHistory::impact_speed;
}

inline double hooke_damping_of(const PairProperties& p, double k_n) {
  return hooke_damping(p.mass_eff, k_n, p.restitution);
}
inline double hertz_damping_of(const PairProperties& p, double k_n) {
  return hertz_damping(p.mass_eff, k_n, p.restitution);
}
inline double flores_damping_of(const PairProperties& p, double k_n) { return flores_damping(k_n, p.restitution); }

inline constexpr std::array<DampingModelEntry, 3> kDampingModels{{
    {.name = name_of(kNormalModelNames, NormalModel::hooke),  // g_n v_n, physics.md eq. (15)
     .model = NormalModel::hooke,
     .parameters = kRestitutionParameters,
     .coefficient = hooke_damping_of,
     .exponent = 0.0,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kNormalModelNames, NormalModel::hertz),  // g_n delta^(1/4) v_n, eq. (19)
     .model = NormalModel::hertz,
     .parameters = kRestitutionParameters,
     .coefficient = hertz_damping_of,
     .exponent = 0.25,
     .needs = kAtContactWithoutHistory},
    {.name = name_of(kNormalModelNames, NormalModel::flores),  // c_n delta^(3/2) v_n, eq. (20)
     .model = NormalModel::flores,
     .parameters = kRestitutionParameters,
     .coefficient = flores_damping_of,
     .exponent = 1.5,
     .needs = {.acts_beyond_contact = false, .history = ContactHistory::impact_speed}},
}};
static_assert(covers(kDampingModels, kNormalModelNames));

inline const DampingModelEntry& damping_model(NormalModel model) { return entry_of(kDampingModels, model); }

}  // namespace demcheck::solver
