// Computed from the frames alone, so that any code that records bodies' positions, velocities and
// total forces is measured the same (docs/physics.md sec. 8.3).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "harness/observe/observables_util.h"
#include "settling.h"

namespace demcheck::kinds::settling {

using obs::kNaN;

namespace {

// |a . b| above this counts as parallel (plates of a box are axis-aligned to 1e-9 in practice).
constexpr double kParallel = 1.0 - 1e-9;

bool is_sphere(const Case& c, std::size_t b) { return c.bodies[b].shape == Shape::sphere; }
bool is_free_sphere(const Case& c, std::size_t b) { return is_sphere(c, b) && c.bodies[b].motion == Motion::free; }

// Sum over free spheres of 1/2 m v^2 + 1/2 I w^2 with I = 2/5 m r^2 (a solid sphere).
double kinetic_energy(const Case& c, const Frame& f) {
  double total = 0.0;
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    if (!is_free_sphere(c, b)) continue;
    const double m = c.bodies[b].mass, r = c.bodies[b].radius;
    total += 0.5 * m * f.bodies[b].velocity.squaredNorm() + 0.5 * 0.4 * m * r * r * f.bodies[b].angular_velocity.squaredNorm();
  }
  return total;
}

// The floor: the plate whose normal points up (against gravity); -1 if there is none.
int floor_plate(const Case& c, const Vec3& up) {
  for (std::size_t b = 0; b < c.bodies.size(); ++b)
    if (c.bodies[b].shape == Shape::plate && c.bodies[b].normal.normalized().dot(up) > kParallel) return static_cast<int>(b);
  return -1;
}

// The horizontal cross-section of a box container: two pairs of facing walls (opposite normals,
// perpendicular to up and to each other); the product of their inner widths. NaN otherwise.
double cross_section(const Case& c, const Vec3& up) {
  std::vector<std::pair<Vec3, double>> widths;  // (normal of the first wall, inner width)
  for (std::size_t a = 0; a < c.bodies.size(); ++a) {
    const BodySpec& wa = c.bodies[a];
    if (wa.shape != Shape::plate || std::abs(wa.normal.normalized().dot(up)) > 1.0 - kParallel) continue;
    for (std::size_t b = a + 1; b < c.bodies.size(); ++b) {
      const BodySpec& wb = c.bodies[b];
      if (wb.shape != Shape::plate || wa.normal.normalized().dot(wb.normal.normalized()) > -kParallel) continue;
      widths.emplace_back(wa.normal.normalized(), (wb.position - wa.position).dot(wa.normal.normalized()));
    }
  }
  for (std::size_t p = 0; p < widths.size(); ++p)
    for (std::size_t q = p + 1; q < widths.size(); ++q)
      if (std::abs(widths[p].first.dot(widths[q].first)) < 1.0 - kParallel) return widths[p].second * widths[q].second;
  return kNaN;
}

// The mean container load over the hold window (see observe() below) into o.
void container_load(const Case& c, const Trajectory& t, std::size_t settled, double mass, const Vec3& up,
                    Observables& o) {
  const char* key = "container_load_ratio";
  const double g = c.gravity.norm();
  if (g == 0.0 || mass == 0.0) {
    o.values[key] = kNaN;
    o.notes[key] = "no gravity: there is no weight to carry";
    return;
  }
  if (settled >= t.frames.size()) {
    o.values[key] = kNaN;
    o.notes[key] = "never settled: no hold window";
    return;
  }
  std::size_t end = settled;
  while (end + 1 < t.frames.size() && t.frames[end].time < t.frames[settled].time + c.stop.hold_time) ++end;
  const double window = t.frames[end].time - t.frames[settled].time;
  if (!(window > 0.0)) {
    o.values[key] = kNaN;
    o.notes[key] = "no frame after the settled one: no hold window ([stop].hold_time)";
    return;
  }
  auto momentum = [&](const Frame& f) {
    Vec3 p = Vec3::Zero();
    for (std::size_t b = 0; b < c.bodies.size(); ++b)
      if (is_free_sphere(c, b)) p += c.bodies[b].mass * f.bodies[b].velocity;
    return p;
  };
  const Vec3 change = momentum(t.frames[end]) - momentum(t.frames[settled]);
  o.values[key] = 1.0 + change.dot(up) / (mass * g * window);
  if (window < c.stop.hold_time * (1.0 - 1e-9))
    o.notes[key] = fmt::format("the run ended {:g} s into the {:g} s hold window", window, c.stop.hold_time);
}

}  // namespace

// settle_time         first frame from [stop].min_time on with the kinetic energy below [stop].kinetic_energy
// kinetic_energy_end  of the last frame [J]
// container_load_ratio  the mean force of the plates on the bed along up over the hold window
//                     [settle_time, settle_time + hold_time] (or to the last frame), over the bed's
//                     weight M g. Newton for the free bodies over the window T: the plates' impulse is
//                     P(end) - P(start) - M g T (sphere-sphere forces cancel in pairs), so the ratio is
//                     1 + (P(end) - P(start)) . up / (M g T), exact whatever the frame spacing. 1 for a
//                     bed at rest; a bed below E J at both ends moves its momentum by at most
//                     2 sqrt(2 M E), i.e. the ratio lies within 2 sqrt(2 E / M) / (g T) of 1.
// bed_height          twice the volume-weighted mean height of the sphere centres above the floor
//                     (a uniform bed of height H has its centroid at H/2) [m], last frame
// packing_fraction    sphere volume over cross-section x bed_height (a box container only)
// coordination_number sphere-sphere contacts per sphere in the last frame, 2 C / N
// escaped             spheres whose centre is behind some plate in the last frame (0 for a container that holds)
// tangential_off_plane_max  the largest |F_t . n| / (|F_n| + |F_t|) over the recorded contacts with a
//                     friction force: 0 when the stored displacement is carried into each step's
//                     tangent plane (physics.md eq. (95a)); the bed's contacts turn as it settles. Over
//                     |F_n| + |F_t| rather than |F_t|: a nearly vanishing F_t split off a contact force
//                     (a code that reports only the total) would show its round-off
void observe(const Case& c, const Trajectory& t, Observables& o) {
  const Frame& last = t.frames.back();
  const double g = c.gravity.norm();
  const Vec3 up = g > 0.0 ? Vec3(-c.gravity / g) : Vec3(Vec3::UnitZ());
  std::size_t settled = t.frames.size();
  for (std::size_t k = 0; k < t.frames.size() && settled == t.frames.size(); ++k)
    if (t.frames[k].time >= c.stop.min_time && kinetic_energy(c, t.frames[k]) < c.stop.kinetic_energy) settled = k;
  o.values["settle_time"] = settled < t.frames.size() ? t.frames[settled].time : kNaN;
  if (settled == t.frames.size()) o.notes["settle_time"] = "the kinetic energy stayed above [stop].kinetic_energy";
  o.values["kinetic_energy_end"] = kinetic_energy(c, last);

  double mass = 0.0, volume = 0.0, weighted_height = 0.0;
  long spheres = 0, escaped = 0;
  const int floor = floor_plate(c, up);
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    if (!is_free_sphere(c, b)) continue;
    const double r = c.bodies[b].radius;
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    mass += c.bodies[b].mass;
    volume += v;
    ++spheres;
    if (floor >= 0) weighted_height += v * (last.bodies[b].position - c.bodies[floor].position).dot(up);
    for (std::size_t p = 0; p < c.bodies.size(); ++p)
      if (c.bodies[p].shape == Shape::plate &&
          (last.bodies[b].position - c.bodies[p].position).dot(c.bodies[p].normal.normalized()) < 0.0) {
        ++escaped;
        break;
      }
  }
  container_load(c, t, settled, mass, up, o);
  const double height = floor >= 0 && volume > 0.0 ? 2.0 * weighted_height / volume : kNaN;
  o.values["bed_height"] = height;
  if (floor < 0) o.notes["bed_height"] = o.notes["packing_fraction"] = "no plate faces up: no floor to measure from";
  const double area = cross_section(c, up);
  o.values["packing_fraction"] = volume / (area * height);
  if (floor >= 0 && std::isnan(area)) o.notes["packing_fraction"] = "the container has no two pairs of facing walls";
  long sphere_contacts = 0;
  for (const ContactSample& s : last.contacts)
    sphere_contacts += is_sphere(c, static_cast<std::size_t>(s.body_i)) && is_sphere(c, static_cast<std::size_t>(s.body_j)) &&
                       s.overlap > 0.0;
  o.values["coordination_number"] = spheres > 0 ? 2.0 * static_cast<double>(sphere_contacts) / static_cast<double>(spheres) : kNaN;
  o.values["escaped"] = static_cast<double>(escaped);
  double off_plane = 0.0;
  long with_friction = 0;
  for (const Frame& f : t.frames)
    for (const ContactSample& s : f.contacts) {
      const double magnitude = s.tangential_force.norm();
      if (magnitude == 0.0) continue;
      ++with_friction;
      off_plane = std::max(off_plane, std::abs(s.tangential_force.dot(s.normal)) / (s.normal_force.norm() + magnitude));
    }
  o.values["tangential_off_plane_max"] = with_friction > 0 ? off_plane : kNaN;
  if (with_friction == 0) o.notes["tangential_off_plane_max"] = "no recorded contact carries a friction force";
}

}  // namespace demcheck::kinds::settling
