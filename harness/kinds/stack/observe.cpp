#include <algorithm>
#include <limits>

#include "harness/observe/observables_util.h"
#include "stack.h"

namespace demcheck::kinds::stack {

// docs/physics.md sec. 7.1: lateral drift (displacement perpendicular to gravity) and spin, maxima
// over all frames and bodies; final overlaps of each touching pair, bodies named from the bottom
// (plate) up.
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const Vec3 up = c.bodies[obs::plate_body(c)].normal.normalized();
  double drift = 0.0, spin = 0.0;
  for (const Frame& f : t.frames) {
    for (std::size_t b = 0; b < f.bodies.size(); ++b) {
      drift = std::max(drift, obs::tangential(f.bodies[b].position - t.frames.front().bodies[b].position, up).norm());
      spin = std::max(spin, f.bodies[b].angular_velocity.norm());
    }
  }
  o.values["lateral_drift_max"] = drift;
  o.values["spin_max"] = spin;
  double speed = 0.0;
  for (const BodySample& b : t.frames.back().bodies) speed = std::max(speed, b.velocity.norm());
  o.values["max_speed_end"] = speed;
  for (const ContactSample& s : t.frames.back().contacts) {
    const Frame& last = t.frames.back();
    auto height = [&](int b) {
      return c.bodies[b].shape == Shape::plate ? -std::numeric_limits<double>::infinity()
                                               : last.bodies[b].position.dot(up);
    };
    const int lower = height(s.body_i) < height(s.body_j) ? s.body_i : s.body_j;
    const int upper = lower == s.body_i ? s.body_j : s.body_i;
    o.values["overlap_" + t.body_names[lower] + "_" + t.body_names[upper]] = s.overlap;
  }
}

}  // namespace demcheck::kinds::stack
