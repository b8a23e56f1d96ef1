#include <algorithm>

#include "harness/observe/observables_util.h"
#include "rolling.h"

namespace demcheck::kinds::rolling {

using obs::kNaN;

// docs/physics.md sec. 7.6: slip ends when the Coulomb clip releases for good (the last sliding
// frame before the stop, plus one); pure rolling is reached when the contact point's slip speed
// |v_t + w x (-r m)| falls below observe.roll_tolerance (later: the tangential dashpot damps the last
// of the slip slowly). Stop as in test 5; a sphere that slides until it stops ends its slip there. The
// rolling torque is |M_r| between the end of slip and the stop (after observe.window_start), or over
// the whole slide when the slip ends with the stop.
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const int plate = obs::plate_body(c);
  const Vec3 up = c.bodies[plate].normal.normalized();
  const double radius = c.bodies[body].radius;
  const std::size_t stop = obs::stop_frame(t, body, c.observe.stop_speed);
  const std::size_t end = std::min(stop, t.frames.size());
  std::size_t slip_end = t.frames.size();
  for (std::size_t k = 0; k < end; ++k)
    for (const ContactSample& s : t.frames[k].contacts)
      if (obs::joins(s, body, plate) && s.sliding) slip_end = k + 1;
  // Slid until the stop: the slip ends as the sphere stops (mu_r >= mu holds its spin at zero).
  if (slip_end >= end) slip_end = stop;
  const std::size_t rolling_from = obs::first_fall_below(t, c.observe.roll_tolerance, [&](const Frame& f) {
    const BodySample& b = f.bodies[body];
    return obs::tangential(b.velocity + b.angular_velocity.cross(-radius * up), up).norm();
  });
  auto time_at = [&](std::size_t k) { return k < t.frames.size() ? t.frames[k].time : kNaN; };
  const Vec3 start = t.frames.front().bodies[body].position;
  o.values["slip_end_time"] = time_at(slip_end);
  o.values["slip_end_speed"] =
      slip_end < t.frames.size() ? obs::tangential(t.frames[slip_end].bodies[body].velocity, up).norm() : kNaN;
  o.values["pure_rolling_time"] = time_at(rolling_from);
  o.values["stop_time"] = time_at(stop);
  o.values["stop_distance"] =
      stop < t.frames.size() ? obs::tangential(t.frames[stop].bodies[body].position - start, up).norm() : kNaN;
  const double from = slip_end == stop ? c.observe.window_start : std::max(c.observe.window_start, time_at(slip_end));
  const double to = stop < t.frames.size() ? t.frames[stop].time : t.frames.back().time;
  const obs::Spread spread = obs::torque_spread(t, body, plate, from, to, [](const ContactSample& s) {
    return s.rolling_torque.norm();
  });
  o.values["rolling_torque_mean"] = spread.mean;
  o.values["rolling_torque_spread"] = spread.relative;
}

}  // namespace demcheck::kinds::rolling
