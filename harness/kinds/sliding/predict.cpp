#include <algorithm>

#include "demcheck/analytic/case_values.h"
#include "sliding.h"

namespace demcheck::kinds::sliding {

using namespace analytic;

// docs/physics.md sec. 7.5, eqs. (77)-(78): constant deceleration mu g. Cohesion changes nothing
// here: the Coulomb limit acts on the net normal force (physics.md sec. 3), which on a level plate
// carries the weight m g whatever the cohesion (the elastic force grows by F_c to balance it).
// The observables stop the clock when the speed falls below observe.stop_speed v_s, so the closed
// forms do too (eqs. (77a), (78a)): the distance and time from v0 down to v_s.
Expectations predict(const Case& c) {
  const BodySpec& box = moving_body(c);
  const Pair p = pair_of(c, box, plate_of(c));
  const double v0 = box.velocity.norm();
  const double v_s = std::min(c.observe.stop_speed, v0);
  const double g = gravity_of(c);
  return {{"distance",
           {sliding_distance(v0, p.friction, g) - sliding_distance(v_s, p.friction, g),
            "d = (v0^2 - v_s^2)/(2 mu g), v_s = observe.stop_speed (physics.md eqs. (77), (77a))"}},
          {"stop_time",
           {sliding_stop_time(v0, p.friction, g) - sliding_stop_time(v_s, p.friction, g),
            "t = (v0 - v_s)/(mu g) (physics.md eqs. (78), (78a))"}}};
}

}  // namespace demcheck::kinds::sliding
