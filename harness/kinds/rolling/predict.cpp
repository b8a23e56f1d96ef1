#include <algorithm>

#include "demcheck/analytic/case_values.h"
#include "rolling.h"

namespace demcheck::kinds::rolling {

using namespace analytic;

// docs/physics.md sec. 7.6, eqs. 79-82: a rigid sphere with constant torques. The observables stop the
// clock when the speed falls below observe.stop_speed v_s, so the closed forms do too (eq. (82a)).
// With mu_r >= mu the rolling resistance holds the spin at zero: the sphere slides to rest, its slip
// ends as it stops, and the resisting torque is the friction torque mu r m g that it cancels (eq. (81a)).
Expectations predict(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const Pair p = pair_of(c, sphere, plate_of(c));
  if (p.cohesion_force != 0.0 || !sphere.angular_velocity.isZero(0.0)) return {};
  const double v0 = sphere.velocity.norm();
  const double g = gravity_of(c);
  const double inertia = solid_sphere_inertia(sphere.mass, sphere.radius);
  const RollingPrediction r =
      analytic::rolling(v0, p.friction, p.rolling_friction, sphere.radius, sphere.mass, g, inertia);
  const std::string rigid = "rigid sphere, I = 2/5 m r^2, constant M_r (physics.md sec. 7.6-7.7 closed form)";
  const std::string to_v_s = "; to the speed v_s = observe.stop_speed (physics.md eq. (82a))";
  if (p.rolling_friction >= p.friction) {
    const double v_s = std::min(c.observe.stop_speed, v0);
    const double stop = sliding_stop_time(v0, p.friction, g) - sliding_stop_time(v_s, p.friction, g);
    const std::string slides = "mu_r >= mu: the sphere slides to rest without turning (physics.md eq. (81a))";
    return {{"slip_end_time", {stop, slides + to_v_s}},
            {"stop_time", {stop, slides + to_v_s}},
            {"stop_distance",
             {sliding_distance(v0, p.friction, g) - sliding_distance(v_s, p.friction, g), slides + to_v_s}},
            {"rolling_torque_mean",
             {p.friction * sphere.radius * sphere.mass * g,
              "the friction torque mu r m g, which the rolling resistance cancels (physics.md eq. (81a))"}},
            {"rolling_torque_spread", {0.0, "a constant torque while sliding"}}};
  }
  // Rolling without slip from v1 at a = M_r / (r (m + I / r^2)) (eq. (82)), stopped at v_s.
  const double a = r.rolling_torque / (sphere.radius * (sphere.mass + inertia / (sphere.radius * sphere.radius)));
  const double v_s = std::min(c.observe.stop_speed, r.slip_end_speed);
  const double stop_time = a > 0.0 ? r.stop_time - v_s / a : r.stop_time;
  const double stop_distance = a > 0.0 ? r.stop_distance - v_s * v_s / (2.0 * a) : r.stop_distance;
  return {{"slip_end_time", {r.slip_end_time, "v = w r; " + rigid}},
          {"slip_end_speed", {r.slip_end_speed, "v = w r; " + rigid}},
          {"stop_time", {stop_time, rigid + to_v_s}},
          {"stop_distance", {stop_distance, rigid + to_v_s}},
          {"rolling_torque_mean", {r.rolling_torque, "M_r = mu_r r m g (physics.md eqs. (49), (79))"}},
          // The model's torque is constant while the sphere rolls: zero relative spread.
          {"rolling_torque_spread", {0.0, "constant M_r while rolling (Sunday et al. 2020, sec. 4.1.6)"}}};
}

}  // namespace demcheck::kinds::rolling
