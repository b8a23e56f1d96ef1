#include <algorithm>
#include <cmath>
#include <numeric>

#include "oblique_impact.h"
#include "harness/observe/observables_util.h"

namespace demcheck::kinds::oblique_impact {

using obs::kNaN;

// |v_0t| / |v_0| below this is a head-on impact: 1e-12 is far above round-off (1e-16) and far below
// any angle a scenario can mean (1e-12 rad).
constexpr double kHeadOn = 1e-12;

// docs/physics.md sec. 7.4, eq. 76: e_t = v_t' . t0 / |v_t0| of the centre (Wu et al. 2003), e_n
// likewise along the plate normal, omega' = |w'|; signed, eq. (76a): v_t_out = v' . t0 and
// omega_out_signed = w' . (n_p x t0), positive for the forward roll that friction drives; slid_throughout = 1 if the Coulomb clip was active
// at every recorded step of the contact at which the normal force pushes the bodies apart
// (record_every = 1 makes that every such step). A damped contact ends with a short attraction, the
// dashpot outweighing the spring (physics.md sec. 2.6); there |F_n| is small and passes through 0, the
// clip lets a weak spring force through, and those steps say nothing of whether the impact slid.
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const int plate = obs::plate_body(c);
  const Vec3 up = c.bodies[plate].normal.normalized();
  const Vec3 v0 = t.frames.front().bodies[body].velocity;
  const Vec3 v0_t = v0 - v0.dot(up) * up;
  const double v0_n = std::abs(v0.dot(up));
  o.values["phi_deg"] = std::atan2(v0_t.norm(), v0_n) * 180.0 / obs::kPi;
  const obs::ContactSpan span = obs::contact_span(t, body, plate);
  if (!span.began || !span.ended) {
    for (const char* m : {"e_t", "e_n", "omega_out", "omega_out_signed", "v_t_out", "slid_throughout"}) {
      o.values[m] = kNaN;
      o.notes[m] = span.began ? "the contact did not end within the run" : "the sphere never touched the plate";
    }
    return;
  }
  const BodySample& after = t.frames[span.end].bodies[body];
  // A head-on impact has no tangent t0: its tangential speed is round-off (a rotated copy of the scene
  // leaves about 1e-16 |v0|), below which e_t would be that round-off's quotient.
  const bool oblique = v0_t.norm() > kHeadOn * v0.norm();
  o.values["e_t"] = oblique ? after.velocity.dot(v0_t.normalized()) / v0_t.norm() : kNaN;
  o.values["e_n"] = after.velocity.dot(up) / v0_n;
  o.values["omega_out"] = after.angular_velocity.norm();
  const Vec3 t0 = oblique ? Vec3(v0_t.normalized()) : Vec3(Vec3::Zero());
  o.values["v_t_out"] = oblique ? after.velocity.dot(t0) : kNaN;
  o.values["omega_out_signed"] = oblique ? after.angular_velocity.dot(up.cross(t0)) : kNaN;
  bool slid = true;
  for (std::size_t k = span.begin; k < span.end; ++k)
    for (const ContactSample& s : t.frames[k].contacts)
      if (obs::joins(s, body, plate) && s.normal_force.dot(s.normal) > 0.0) slid = slid && s.sliding;
  o.values["slid_throughout"] = slid ? 1.0 : 0.0;
}

// Onset of full sliding: the smallest angle from which every larger angle of the sweep slid
// throughout its contact. Saturation: the smallest angle from which omega' stays within
// observe.saturation_tolerance (relative) of its value at the largest angle.
Observables observe_sweep(const std::vector<const Case*>& cases, const std::vector<const Observables*>& per_case) {
  Observables o;
  if (cases.empty()) return o;
  std::vector<std::size_t> order(cases.size());
  std::iota(order.begin(), order.end(), 0);
  auto phi = [&](std::size_t k) { return per_case[k]->values.at("phi_deg"); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return phi(a) < phi(b); });
  const double plateau = per_case[order.back()]->values.at("omega_out");
  const double tolerance = cases.front()->observe.saturation_tolerance;
  double onset = kNaN, saturation = kNaN;
  for (std::size_t n = order.size(); n-- > 0;) {
    const Observables& v = *per_case[order[n]];
    if (v.values.at("slid_throughout") != 1.0) break;
    onset = phi(order[n]);
  }
  for (std::size_t n = order.size(); n-- > 0;) {
    if (!(std::abs(per_case[order[n]]->values.at("omega_out") - plateau) <= tolerance * plateau)) break;
    saturation = phi(order[n]);
  }
  o.values["onset_full_sliding_deg"] = onset;
  o.values["omega_saturation_deg"] = saturation;
  o.notes["onset_full_sliding_deg"] = "smallest swept angle from which every contact slid at every step";
  o.notes["omega_saturation_deg"] = "smallest swept angle from which omega' is within the saturation tolerance of its plateau";
  return o;
}

}  // namespace demcheck::kinds::oblique_impact
