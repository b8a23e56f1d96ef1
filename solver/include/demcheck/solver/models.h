// The registry of contact models: one table maps a model's name to the function that builds its
// normal and tangential parameters for a body pair. Adding a model means one line here.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "demcheck/solver/normal.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {

// Effective values of one body pair (physics.md sec. 1), computed once at setup.
struct PairProperties {
  double young_eff = 0.0;          // E*
  double shear_eff = 0.0;          // G*
  double radius_eff = 0.0;         // R
  double mass_eff = 0.0;           // M
  double restitution = 0.0;        // e (mixed)
  double characteristic_velocity = 1.0;  // v_c (Hooke stiffness)
};

struct ContactLaw {
  NormalParameters normal;
  TangentialParameters tangential;
};

using ContactLawBuilder = ContactLaw (*)(const PairProperties&);

struct ModelEntry {
  std::string_view name;
  NormalModel model;
  ContactLawBuilder build;
};

inline ContactLaw build_hooke(const PairProperties& p) {
  const NormalParameters normal =
      hooke_normal(p.young_eff, p.radius_eff, p.mass_eff, p.restitution, p.characteristic_velocity);
  return {normal, hooke_tangential(normal)};
}

inline ContactLaw build_hertz(const PairProperties& p) {
  return {hertz_normal(p.young_eff, p.radius_eff, p.mass_eff, p.restitution),
          mindlin_tangential(p.shear_eff, p.radius_eff, p.mass_eff, p.restitution)};
}

inline ContactLaw build_flores(const PairProperties& p) {
  return {flores_normal(p.young_eff, p.radius_eff, p.restitution),
          mindlin_tangential(p.shear_eff, p.radius_eff, p.mass_eff, p.restitution)};
}

inline constexpr std::array<ModelEntry, 3> kModelRegistry{{
    {"hooke", NormalModel::hooke, build_hooke},
    {"hertz", NormalModel::hertz, build_hertz},
    {"flores", NormalModel::flores, build_flores},
}};

inline std::optional<NormalModel> normal_model_from_name(std::string_view name) {
  for (const ModelEntry& entry : kModelRegistry)
    if (entry.name == name) return entry.model;
  return std::nullopt;
}

inline ContactLaw build_contact_law(NormalModel model, const PairProperties& pair) {
  for (const ModelEntry& entry : kModelRegistry)
    if (entry.model == model) return entry.build(pair);
  return {};
}

}  // namespace demcheck::solver
