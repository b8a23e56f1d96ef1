// The rolling resistance (physics.md sec. 5.2): one law, a torque of at most mu_r r |F_n| against the
// relative rolling (rolling.h), on where a pair's mu_r > 0. It has no name of its own: a second law
// would add a name table to core/vocabulary.h and a `model` to the entry, as cohesion_models.h has.
#pragma once

#include <array>
#include <span>

#include "demcheck/solver/sub_model.h"

namespace demcheck::solver {

// mu_r: the smaller of the two (physics.md eq. (11)).
inline constexpr MaterialParameter kRollingFriction{"rolling_friction", &Material::rolling_friction, "mu_r", "-",
                                                    Domain::non_negative, smaller<&Material::rolling_friction>};
inline constexpr std::array<MaterialParameter, 1> kRollingParameters{{kRollingFriction}};

// The law keeps nothing from one step to the next: its torque comes from the bodies' predicted
// angular velocities of this step (physics.md sec. 5.1). The many-body path stores lambda and the
// axis (rolling.h) between two passes of one step only.
struct RollingModelEntry {
  std::span<const MaterialParameter> parameters;
  Needs needs;
};

inline constexpr RollingModelEntry kRollingModel{.parameters = kRollingParameters, .needs = kAtContactWithoutHistory};

}  // namespace demcheck::solver
