#include <cmath>

#include "harness/observe/observables_util.h"
#include "spinning.h"

namespace demcheck::kinds::spinning {

// docs/physics.md sec. 7.7: the spin stops when |w . m| first falls below observe.stop_spin; torque
// statistics of |M_t| between observe.window_start and the stop; the static overlap averaged over
// that window. m is the plate's normal, or the line of centres from the sphere below at the start.
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const int plate = obs::partner_body(c, body);
  if (plate < 0) return;
  const Vec3 up = c.bodies[plate].shape == Shape::plate
                      ? Vec3(c.bodies[plate].normal.normalized())
                      : Vec3((t.frames.front().bodies[body].position - t.frames.front().bodies[plate].position).normalized());
  const std::size_t stop = obs::first_fall_below(
      t, c.observe.stop_spin, [&](const Frame& f) { return std::abs(f.bodies[body].angular_velocity.dot(up)); });
  o.values["spin_stop_time"] = stop < t.frames.size() ? t.frames[stop].time : obs::kNaN;
  const double to = stop < t.frames.size() ? t.frames[stop].time : t.frames.back().time;
  const obs::Spread torque = obs::torque_spread(t, body, plate, c.observe.window_start, to,
                                                [](const ContactSample& s) { return s.spinning_torque.norm(); });
  o.values["spin_torque_mean"] = torque.mean;
  o.values["spin_torque_spread"] = torque.relative;
  const obs::Spread overlap = obs::torque_spread(t, body, plate, c.observe.window_start, to,
                                                 [](const ContactSample& s) { return s.overlap; });
  o.values["static_overlap"] = overlap.mean;
}

}  // namespace demcheck::kinds::spinning
