#include "demcheck/analytic/case_values.h"
#include "sliding.h"

namespace demcheck::kinds::sliding {

using namespace analytic;

// docs/physics.md sec. 7.5, eqs. (77)-(78): constant deceleration mu g. Cohesion changes nothing
// here: the Coulomb limit acts on the net normal force (physics.md sec. 3), which on a level plate
// carries the weight m g whatever the cohesion (the elastic force grows by F_c to balance it).
Expectations predict(const Case& c) {
  const BodySpec& box = moving_body(c);
  const Pair p = pair_of(c, box, plate_of(c));
  const double v0 = box.velocity.norm();
  const double g = gravity_of(c);
  return {{"distance", {sliding_distance(v0, p.friction, g), "d = v0^2/(2 mu g) (physics.md eq. (77))"}},
          {"stop_time", {sliding_stop_time(v0, p.friction, g), "t = v0/(mu g) (physics.md eq. (78))"}}};
}

}  // namespace demcheck::kinds::sliding
