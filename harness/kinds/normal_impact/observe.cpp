#include <algorithm>
#include <cmath>

#include "normal_impact.h"
#include "harness/observe/observables_util.h"

namespace demcheck::kinds::normal_impact {

using obs::kNaN;

// docs/physics.md sec. 7.3: e' = -(v_j' - v_i') . n0 / ((v_j - v_i) . n0), n0 the initial line of
// centres (against a plate, its normal), the "after" state being the last frame: free flight once the
// bodies have separated (the run lasts past the contact). If they still overlap at the end, e' is the
// residual separation speed (~0 for e = 0). This needs no recorded contact frame, so a rigid code
// whose impact lasts less than one recorded frame is measured the same way. The contact time and the
// maximum overlap come from the gap over the frames, its two zero crossings interpolated linearly:
// |x_j - x_i| - r_i - r_j between two spheres, (x_i - x_p) . n_p - r_i against a plate (any point of
// its plane may be its position). The peak normal force is read from the recorded contacts.
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const int i = obs::moving_body(c);
  const int j = obs::partner_body(c, i);
  if (j < 0) return;
  const bool plate = c.bodies[j].shape == Shape::plate;
  const Frame& first = t.frames.front();
  const Frame& last = t.frames.back();
  const Vec3 plate_normal = plate ? Vec3(c.bodies[j].normal.normalized()) : Vec3(Vec3::UnitZ());
  // From i towards j: against a plate, into it.
  const Vec3 line = plate ? Vec3(-plate_normal) : Vec3((first.bodies[j].position - first.bodies[i].position).normalized());
  auto approach = [&](const Frame& f) { return (f.bodies[j].velocity - f.bodies[i].velocity).dot(line); };
  auto gap = [&](const Frame& f) {
    if (plate) return (f.bodies[i].position - f.bodies[j].position).dot(plate_normal) - c.bodies[i].radius;
    return (f.bodies[j].position - f.bodies[i].position).norm() - c.bodies[i].radius - c.bodies[j].radius;
  };
  if (gap(last) > 0.0 && approach(last) <= 0.0) {
    o.values["e_out"] = kNaN;
    o.notes["e_out"] = "the bodies never touched";
    return;
  }
  o.values["e_out"] = -approach(last) / approach(first);
  if (gap(last) <= 0.0) o.notes["e_out"] = "contact still open at the end of the run: residual separation speed";
  std::size_t begin = t.frames.size(), end = t.frames.size();
  double max_overlap = 0.0;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const double g = gap(t.frames[k]);
    if (g <= 0.0 && begin == t.frames.size()) begin = k;
    if (g > 0.0 && begin < t.frames.size() && end == t.frames.size()) end = k;
    if (begin < t.frames.size() && end == t.frames.size()) max_overlap = std::max(max_overlap, -g);
  }
  o.values["max_overlap"] = max_overlap;
  // The largest normal force along n on j over the recorded frames of the contact (eqs. (69a), (71c)).
  double peak = kNaN;
  for (std::size_t k = begin; k < std::min(end, t.frames.size()); ++k)
    for (const ContactSample& s : t.frames[k].contacts)
      if (obs::joins(s, i, j)) {
        const double f = std::abs(s.normal_force.dot(s.normal));
        peak = std::isnan(peak) ? f : std::max(peak, f);
      }
  o.values["peak_normal_force"] = peak;
  if (std::isnan(peak)) o.notes["peak_normal_force"] = "no contact force recorded on the frames of the contact";
  if (begin > 0 && begin < t.frames.size() && end < t.frames.size()) {
    const double start = obs::zero_crossing(t.frames[begin - 1], t.frames[begin], gap);
    const double stop = obs::zero_crossing(t.frames[end - 1], t.frames[end], gap);
    o.values["contact_time"] = stop - start;
  } else {
    o.values["contact_time"] = kNaN;
    o.notes["contact_time"] = begin == t.frames.size() ? "no recorded frame with the bodies overlapping"
                                                        : "the contact did not end within the run";
  }
}

}  // namespace demcheck::kinds::normal_impact
