#include <algorithm>
#include <cmath>
#include <limits>

#include "cohesion.h"
#include "harness/observe/observables_util.h"

namespace demcheck::kinds::cohesion {

using obs::kNaN;

// docs/physics.md sec. 7.2: held = the two bodies still overlap at the end; the settled forces are
// the last frame's normal force on j along n, elastic part (without cohesion) and net (with it);
// min_overlap is the smallest overlap after gravity is switched on (0 reached = the contact let go);
// bond_number is the last frame's cohesive force over the hanging body's weight, Bo = F_c / (m g)
// (physics.md eq. (45)).
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const int hanging = obs::moving_body(c);
  const int other = hanging == 0 ? 1 : 0;
  // The smallest overlap once gravity pulls: how close the contact came to letting go.
  double min_overlap = std::numeric_limits<double>::infinity();
  const ContactSample* last = nullptr;
  for (const Frame& f : t.frames) {
    if (f.time < c.gravity_start) continue;
    for (const ContactSample& s : f.contacts)
      if (obs::joins(s, hanging, other)) min_overlap = std::min(min_overlap, s.overlap);
  }
  for (const ContactSample& s : t.frames.back().contacts)
    if (obs::joins(s, hanging, other)) last = &s;
  o.values["held"] = last != nullptr ? 1.0 : 0.0;
  o.values["min_overlap"] = std::isfinite(min_overlap) ? min_overlap : kNaN;
  if (last != nullptr) {
    o.values["settled_net_force"] = last->normal_force.dot(last->normal);
    o.values["settled_elastic_force"] = (last->normal_force - last->cohesion_force).dot(last->normal);
    const double weight = c.bodies[static_cast<std::size_t>(hanging)].mass * c.gravity.norm();
    if (weight > 0.0) o.values["bond_number"] = last->cohesion_force.norm() / weight;
  } else {
    o.values["settled_net_force"] = kNaN;
    o.values["settled_elastic_force"] = kNaN;
    o.notes["settled_net_force"] = o.notes["settled_elastic_force"] = "separated: no contact at the end";
  }
}

}  // namespace demcheck::kinds::cohesion
