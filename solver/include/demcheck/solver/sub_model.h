// What every entry of a sub-model registry declares besides its law: the material values it reads
// (with units and the values they may take), how a pair of materials combines them, whether it acts
// beyond contact and what it keeps from one step of a contact to the next. The registries
// (normal_models.h, damping_models.h, tangential_models.h, cohesion_models.h, rolling_models.h,
// spinning_models.h) are plain data read once, when a pair law is built (pair_law.cpp); the force
// path runs the laws' own function templates and never reads a registry.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string_view>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

// The values a parameter may take.
enum class Domain {
  positive,       // (0, inf)
  non_negative,   // [0, inf)
  unit_interval,  // [0, 1]
  poisson_ratio,  // (-1, 0.5): E* and G* stay finite
};

// How a pair's value of a material parameter comes from the two materials' values.
using Mixing = double (*)(const Material& a, const Material& b);

// The smaller of the two materials' values (Chrono's rule, physics.md eq. (11)).
template <double Material::*field>
double smaller(const Material& a, const Material& b) {
  return std::min(a.*field, b.*field);
}

// One value a sub-model reads of a material: its key in the scenario's [materials.NAME] table,
// where Material keeps it, physics.md's symbol and unit, and how a pair combines it.
struct MaterialParameter {
  std::string_view key;
  double Material::*field;
  std::string_view symbol;
  std::string_view unit;
  Domain domain;
  Mixing mixing;
};

// One value a cohesion law reads, under [materials.NAME.cohesion]. A pair combines cohesion by the
// force of each material's law, not parameter by parameter (cohesion_models.h).
struct CohesionParameter {
  std::string_view key;
  double Cohesion::*field;
  std::string_view symbol;
  std::string_view unit;
  Domain domain;
};

// What a contact keeps from one step to the next for a sub-model (erased when it opens,
// physics.md sec. 3.2).
enum class ContactHistory {
  none,
  tangential_displacement,  // delta_t (physics.md eq. (31))
  impact_speed,             // v_o (physics.md eq. (22))
};

struct Needs {
  // A law that pulls at a gap (a JKR neck, a liquid bridge) needs its contacts found before the
  // bodies touch; this solver finds contacts at overlap, so make_pair_law refuses such a law.
  bool acts_beyond_contact = false;
  ContactHistory history = ContactHistory::none;
};
inline constexpr Needs kAtContactWithoutHistory{.acts_beyond_contact = false, .history = ContactHistory::none};

// The entry of `model` in `registry` (each registry covers its name table: static_assert there).
template <class Entry, std::size_t N, class Model>
constexpr const Entry& entry_of(const std::array<Entry, N>& registry, Model model) {
  for (const Entry& entry : registry)
    if (entry.model == model) return entry;
  throw std::invalid_argument("solver: no sub-model registered for this name");
}

// Whether `registry` has exactly one entry for each word of `names`, under that word.
template <class Entry, std::size_t N, class Model, std::size_t M>
constexpr bool covers(const std::array<Entry, N>& registry, const std::array<Keyword<Model>, M>& names) {
  if (N != M) return false;
  for (const Keyword<Model>& word : names) {
    int found = 0;
    for (const Entry& entry : registry) found += entry.model == word.value && entry.name == word.name;
    if (found != 1) return false;
  }
  return true;
}

}  // namespace demcheck::solver
