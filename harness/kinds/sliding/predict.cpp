#include "demcheck/analytic/case_values.h"
#include "sliding.h"

namespace demcheck::kinds::sliding {

using namespace analytic;

// docs/physics.md sec. 7.5, eqs. 77-78: constant deceleration mu g (no cohesion).
Expectations predict(const Case& c) {
  const BodySpec& box = moving_body(c);
  const Pair p = pair_of(c, box, plate_of(c));
  if (p.cohesion_force != 0.0) return {};
  const double v0 = box.velocity.norm();
  const double g = gravity_of(c);
  return {{"distance", {sliding_distance(v0, p.friction, g), "d = v0^2/(2 mu g) (P-eq two_body_d)"}},
          {"stop_time", {sliding_stop_time(v0, p.friction, g), "t = v0/(mu g) (P-eq two_body_d)"}}};
}

}  // namespace demcheck::kinds::sliding
