#include "harness/observe/observables_util.h"
#include "sliding.h"

namespace demcheck::kinds::sliding {

// docs/physics.md sec. 7.5: distance travelled along the plate until the box stops (its speed first
// falls below observe.stop_speed), and that stop time.
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const Vec3 up = c.bodies[obs::plate_body(c)].normal.normalized();
  const std::size_t stop = obs::stop_frame(t, body, c.observe.stop_speed);
  const std::size_t at = stop < t.frames.size() ? stop : t.frames.size() - 1;
  o.values["distance"] = obs::tangential(t.frames[at].bodies[body].position - t.frames.front().bodies[body].position, up).norm();
  o.values["stop_time"] = stop < t.frames.size() ? t.frames[stop].time : obs::kNaN;
  if (stop >= t.frames.size()) o.notes["stop_time"] = "did not stop within the run; distance is at the end";
}

}  // namespace demcheck::kinds::sliding
