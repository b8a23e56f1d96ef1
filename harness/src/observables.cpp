#include "demcheck/harness/observables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "observables_util.h"

namespace demcheck {

namespace {

using obs::kNaN;

// Test 3 (physics.md eq. (68)): e' = -(v_j' - v_i') . n0 / ((v_j - v_i) . n0), n0 the initial line of
// centres, the "after" state being the last frame: free flight once the bodies have separated (the
// run lasts past the contact). If they still overlap at the end, e' is the residual separation speed
// (~0 for e = 0). This needs no recorded contact frame, so a rigid code whose impact lasts less than
// one recorded frame is measured the same way. The contact time and the maximum overlap come from the
// gap |x_j - x_i| - r_i - r_j over the frames, its two zero crossings interpolated linearly.
void normal_impact(const Case& c, const Trajectory& t, Observables& o) {
  const int i = 0, j = 1;
  const double radii = c.bodies[i].radius + c.bodies[j].radius;
  const Frame& first = t.frames.front();
  const Frame& last = t.frames.back();
  const Vec3 line = (first.bodies[j].position - first.bodies[i].position).normalized();
  auto approach = [&](const Frame& f) { return (f.bodies[j].velocity - f.bodies[i].velocity).dot(line); };
  auto gap = [&](const Frame& f) { return (f.bodies[j].position - f.bodies[i].position).norm() - radii; };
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

// Test 4: e_t = v_t' . t0 / |v_t0| of the centre (Wu et al. 2003, physics.md eq. (75)), e_n likewise
// along the plate normal, omega' = |w'|; slid_throughout = 1 if the Coulomb clip was active at every
// recorded step of the contact (record_every = 1 makes that every step).
void oblique_impact(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const int plate = obs::plate_body(c);
  const Vec3 up = c.bodies[plate].normal.normalized();
  const Vec3 v0 = t.frames.front().bodies[body].velocity;
  const Vec3 v0_t = v0 - v0.dot(up) * up;
  const double v0_n = std::abs(v0.dot(up));
  o.values["phi_deg"] = std::atan2(v0_t.norm(), v0_n) * 180.0 / obs::kPi;
  const obs::ContactSpan span = obs::contact_span(t, body, plate);
  if (!span.began || !span.ended) {
    for (const char* m : {"e_t", "e_n", "omega_out", "slid_throughout"}) {
      o.values[m] = kNaN;
      o.notes[m] = span.began ? "the contact did not end within the run" : "the sphere never touched the plate";
    }
    return;
  }
  const BodySample& after = t.frames[span.end].bodies[body];
  o.values["e_t"] = v0_t.norm() > 0.0 ? after.velocity.dot(v0_t.normalized()) / v0_t.norm() : kNaN;
  o.values["e_n"] = after.velocity.dot(up) / v0_n;
  o.values["omega_out"] = after.angular_velocity.norm();
  bool slid = true;
  for (std::size_t k = span.begin; k < span.end; ++k)
    for (const ContactSample& s : t.frames[k].contacts)
      if (obs::joins(s, body, plate)) slid = slid && s.sliding;
  o.values["slid_throughout"] = slid ? 1.0 : 0.0;
}

// Test 5: distance travelled along the plate until the box stops (speed below observe.stop_speed
// for the rest of the run), and that stop time.
void sliding(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const Vec3 up = c.bodies[obs::plate_body(c)].normal.normalized();
  const std::size_t stop = obs::stop_frame(t, body, c.observe.stop_speed);
  const std::size_t at = stop < t.frames.size() ? stop : t.frames.size() - 1;
  o.values["distance"] = obs::tangential(t.frames[at].bodies[body].position - t.frames.front().bodies[body].position, up).norm();
  o.values["stop_time"] = stop < t.frames.size() ? t.frames[stop].time : kNaN;
  if (stop >= t.frames.size()) o.notes["stop_time"] = "did not stop within the run; distance is at the end";
}

// Test 6: slip ends when the Coulomb clip releases for good (the last sliding frame before the stop,
// plus one); pure rolling is reached when the contact point's slip speed |v_t + w x (-r m)| falls
// below observe.roll_tolerance (later: the tangential dashpot damps the last of the slip slowly).
// Stop as in test 5. The rolling torque is |M_r| between the end of slip and the stop (after
// observe.window_start).
void rolling(const Case& c, const Trajectory& t, Observables& o) {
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
  if (slip_end >= end) slip_end = t.frames.size();  // slid until the stop (or never touched)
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
  const double from = std::max(c.observe.window_start, time_at(slip_end));
  const double to = stop < t.frames.size() ? t.frames[stop].time : t.frames.back().time;
  const obs::Spread spread = obs::torque_spread(t, body, plate, from, to, [](const ContactSample& s) {
    return s.rolling_torque.norm();
  });
  o.values["rolling_torque_mean"] = spread.mean;
  o.values["rolling_torque_spread"] = spread.relative;
}

// Test 7: the spin stops when |w . m| first falls below observe.stop_spin; torque statistics of
// |M_t| between observe.window_start and the stop; the static overlap averaged over that window.
void spinning(const Case& c, const Trajectory& t, Observables& o) {
  const int body = obs::moving_body(c);
  const int plate = obs::plate_body(c);
  const Vec3 up = c.bodies[plate].normal.normalized();
  const std::size_t stop = obs::first_fall_below(
      t, c.observe.stop_spin, [&](const Frame& f) { return std::abs(f.bodies[body].angular_velocity.dot(up)); });
  o.values["spin_stop_time"] = stop < t.frames.size() ? t.frames[stop].time : kNaN;
  const double to = stop < t.frames.size() ? t.frames[stop].time : t.frames.back().time;
  const obs::Spread torque = obs::torque_spread(t, body, plate, c.observe.window_start, to,
                                                [](const ContactSample& s) { return s.spinning_torque.norm(); });
  o.values["spin_torque_mean"] = torque.mean;
  o.values["spin_torque_spread"] = torque.relative;
  const obs::Spread overlap = obs::torque_spread(t, body, plate, c.observe.window_start, to,
                                                 [](const ContactSample& s) { return s.overlap; });
  o.values["static_overlap"] = overlap.mean;
}

// Test 1: lateral drift (displacement perpendicular to gravity) and spin, maxima over all frames and
// bodies; final overlaps of each touching pair, bodies named from the bottom (plate) up.
void stack(const Case& c, const Trajectory& t, Observables& o) {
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

// Test 2: held = the two bodies still overlap at the end; the settled forces are the last frame's
// normal force on j along n, elastic part (without cohesion) and net (with it); min_overlap is the
// smallest overlap after gravity is switched on (0 reached = the contact let go).
void cohesion(const Case& c, const Trajectory& t, Observables& o) {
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
  } else {
    o.values["settled_net_force"] = kNaN;
    o.values["settled_elastic_force"] = kNaN;
    o.notes["settled_net_force"] = o.notes["settled_elastic_force"] = "separated: no contact at the end";
  }
}

}  // namespace

Observables extract_observables(const Case& c, const Trajectory& t) {
  Observables o;
  if (t.frames.size() < 2) return o;
  switch (c.kind) {
    case TestKind::normal_impact: normal_impact(c, t, o); break;
    case TestKind::oblique_impact: oblique_impact(c, t, o); break;
    case TestKind::sliding: sliding(c, t, o); break;
    case TestKind::rolling: rolling(c, t, o); break;
    case TestKind::spinning: spinning(c, t, o); break;
    case TestKind::stack: stack(c, t, o); break;
    case TestKind::cohesion: cohesion(c, t, o); break;
    case TestKind::settling: obs::settling(c, t, o); break;
  }
  return o;
}

// Onset of full sliding: the smallest angle from which every larger angle of the sweep slid
// throughout its contact. Saturation: the smallest angle from which omega' stays within
// observe.saturation_tolerance (relative) of its value at the largest angle.
Observables extract_sweep_observables(const std::vector<const Case*>& cases,
                                      const std::vector<const Observables*>& per_case) {
  Observables o;
  if (cases.empty() || cases.front()->kind != TestKind::oblique_impact) return o;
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

}  // namespace demcheck
