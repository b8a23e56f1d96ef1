#include <algorithm>
#include <string>

#include "demcheck/analytic/case_values.h"
#include "sliding.h"

namespace demcheck::kinds::sliding {

using namespace analytic;

// docs/physics.md sec. 7.5, eqs. (77)-(78): constant deceleration a. Without cohesion, and with the
// net-load rule (eq. (33a)), a = mu g: on a level plate the net normal force carries the weight m g
// whatever the cohesion. With the default repulsive-load rule (eq. (33)) the Coulomb limit acts on the
// elastic force, which also balances the cohesion of each of the body's resting contact points:
// a = mu (g + n F_c / m) (eq. (77b)). The observables stop the clock when the speed falls below
// observe.stop_speed v_s, so the closed forms do too (eqs. (77a), (78a)): from v0 down to v_s.
Expectations predict(const Case& c) {
  const BodySpec& box = moving_body(c);
  const Pair p = pair_of(c, box, plate_of(c));
  const double v0 = box.velocity.norm();
  const double v_s = std::min(c.observe.stop_speed, v0);
  const double g = gravity_of(c);
  const bool pressed = c.coulomb_load == CoulombLoad::repulsive && p.cohesion_force > 0.0;
  // mu g_eff = a: the closed forms of (77), (78) with g_eff for g.
  const double g_eff = pressed ? g + resting_contact_points(box) * p.cohesion_force / box.mass : g;
  const std::string load = pressed ? "g + n F_c/m for g (eq. (77b)), " : "";
  return {{"distance",
           {sliding_distance(v0, p.friction, g_eff) - sliding_distance(v_s, p.friction, g_eff),
            "d = (v0^2 - v_s^2)/(2 mu g), " + load + "v_s = observe.stop_speed (physics.md eqs. (77), (77a))"}},
          {"stop_time",
           {sliding_stop_time(v0, p.friction, g_eff) - sliding_stop_time(v_s, p.friction, g_eff),
            "t = (v0 - v_s)/(mu g), " + load + "(physics.md eqs. (78), (78a))"}}};
}

}  // namespace demcheck::kinds::sliding
