#include <limits>

#include "cohesion.h"
#include "demcheck/analytic/case_values.h"

namespace demcheck::kinds::cohesion {

using namespace analytic;

// docs/physics.md sec. 7.2, eqs. 65-67: the contact holds if F_c > m g, and then settles where the
// elastic force balances cohesion and weight.
Expectations predict(const Case& c) {
  const BodySpec& hanging = moving_body(c);
  const Pair p = pair_of(c, hanging, partner_of(c, hanging));
  const double g = gravity_of(c);
  switch (cohesion_holds(p.cohesion_force, hanging.mass, g)) {
    case Hold::knife_edge:
      return {{"held", {std::numeric_limits<double>::quiet_NaN(), "knife edge, reported not asserted (physics.md sec. 7.2)"}}};
    case Hold::separates:
      return {{"held", {0.0, "separates: F_c <= m g (physics.md sec. 7.2)"}}};
    case Hold::holds:
      break;
  }
  return {{"held", {1.0, "holds: F_c > m g (physics.md sec. 7.2)"}},
          {"bond_number", {p.cohesion_force / (hanging.mass * g), "Bo = F_c / (m g) of the pair's law (physics.md eq. (45))"}},
          {"settled_elastic_force",
           {settled_elastic_force(p.cohesion_force, hanging.mass, g), "F_c - m g (physics.md sec. 7.2)"}},
          {"settled_net_force",
           {settled_net_force(hanging.mass, g), "elastic minus cohesion = -m g (physics.md sec. 7.2)"}}};
}

}  // namespace demcheck::kinds::cohesion
