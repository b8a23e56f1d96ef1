// The spinning resistance (physics.md sec. 5.3): one law, a torque of at most mu_t r_c |F_n| against
// the relative spin (spinning.h), on where a pair's mu_t > 0. It has no name of its own: a second law
// would add a name table to core/vocabulary.h and a `model` to the entry, as cohesion_models.h has.
#pragma once

#include <array>
#include <span>

#include "demcheck/solver/sub_model.h"

namespace demcheck::solver {

// mu_t: the smaller of the two (physics.md eq. (11)).
inline constexpr MaterialParameter kSpinningFriction{"spinning_friction", &Material::spinning_friction, "mu_t", "-",
                                                     Domain::non_negative, smaller<&Material::spinning_friction>};
inline constexpr std::array<MaterialParameter, 1> kSpinningParameters{{kSpinningFriction}};

// Like rolling, it keeps nothing from one step to the next (physics.md sec. 5.1).
struct SpinningModelEntry {
  std::span<const MaterialParameter> parameters;
  Needs needs;
};

inline constexpr SpinningModelEntry kSpinningModel{.parameters = kSpinningParameters,
                                                  .needs = kAtContactWithoutHistory};

}  // namespace demcheck::solver
