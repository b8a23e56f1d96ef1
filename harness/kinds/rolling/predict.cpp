#include "demcheck/analytic/case_values.h"
#include "rolling.h"

namespace demcheck::kinds::rolling {

using namespace analytic;

// docs/physics.md sec. 7.6, eqs. 79-82: a rigid sphere with constant torques.
Expectations predict(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const Pair p = pair_of(c, sphere, plate_of(c));
  if (p.cohesion_force != 0.0 || !sphere.angular_velocity.isZero(0.0)) return {};
  const RollingPrediction r =
      analytic::rolling(sphere.velocity.norm(), p.friction, p.rolling_friction, sphere.radius, sphere.mass,
                        gravity_of(c), solid_sphere_inertia(sphere.mass, sphere.radius));
  const std::string rigid = "rigid sphere, I = 2/5 m r^2, constant M_r (physics.md sec. 7.6-7.7 closed form)";
  return {{"slip_end_time", {r.slip_end_time, "v = w r; " + rigid}},
          {"slip_end_speed", {r.slip_end_speed, "v = w r; " + rigid}},
          {"stop_time", {r.stop_time, rigid}},
          {"stop_distance", {r.stop_distance, rigid}},
          {"rolling_torque_mean", {r.rolling_torque, "M_r = mu_r r m g (physics.md eqs. (49), (79))"}},
          // The model's torque is constant while the sphere rolls: zero relative spread.
          {"rolling_torque_spread", {0.0, "constant M_r while rolling (Sunday et al. 2020, sec. 4.1.6)"}}};
}

}  // namespace demcheck::kinds::rolling
