// [cloud] and [stop] of a scenario file: a seeded random cloud of spheres, expanded into bodies, and
// the run's end once the bodies have settled.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <numbers>

#include "demcheck/solver/insertion.h"
#include "harness/kinds/kinds.h"
#include "harness/scenario/scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

constexpr std::array<std::string_view, 11> kCloudKeys{
    "name", "count", "material", "density", "mean_radius", "radius_std", "radius_cutoff", "lo", "hi", "seed",
    "max_attempts"};
constexpr std::array<std::string_view, 5> kStopKeys{"kinetic_energy", "kinetic_energy_relative", "min_time",
                                                   "check_every", "hold_time"};

// A cloud of a million spheres would be a different product (and a different memory budget).
constexpr IntBound kCloudCount{1, 1'000'000};
constexpr IntBound kSeed{0, std::numeric_limits<int>::max()};
constexpr IntBound kCheckEvery{1, std::numeric_limits<int>::max()};

}  // namespace

void read_cloud(const Section& root, Case& c) {
  const auto cloud = root.section_if("cloud");
  if (!cloud) return;
  cloud->allow_only(kCloudKeys);
  CloudParams& p = c.cloud;
  solver::CloudSpec& spec = p.spec;
  p.name = cloud->string_or("name", "bead");
  spec.count = cloud->integer("count", kCloudCount);
  p.material = read_material_name(*cloud, c.materials);
  p.density = cloud->number("density", kPositive);
  spec.mean_radius = cloud->number("mean_radius", kPositive);
  spec.radius_std = cloud->number_or("radius_std", kNonNegative, 0.0);
  spec.radius_cutoff = cloud->number_or("radius_cutoff", kNonNegative, 0.0);
  if (spec.radius_std > 0.0 && !cloud->has("radius_cutoff"))
    cloud->fail_missing("radius_cutoff", "a number > 0 (the normal distribution of radii is cut at mean +- cutoff)");
  if (spec.radius_std > 0.0 && spec.radius_cutoff == 0.0)
    cloud->fail("radius_cutoff", "expected a number > 0 when radius_std > 0 (else no radius could be drawn)");
  if (spec.radius_cutoff >= spec.mean_radius)
    cloud->fail("radius_cutoff", fmt::format("expected a cutoff below mean_radius ({}), so that every radius is > 0, got {}",
                                             format_number(spec.mean_radius), format_number(spec.radius_cutoff)));
  if (spec.radius_std == 0.0 && spec.radius_cutoff > 0.0)
    cloud->fail("radius_cutoff", "expected no cutoff when radius_std is 0 (every sphere has mean_radius)");
  spec.lo = cloud->vec3("lo");
  spec.hi = cloud->vec3("hi");
  const double largest = spec.mean_radius + spec.radius_cutoff;
  for (int a = 0; a < 3; ++a) {
    if (spec.hi[a] - spec.lo[a] <= 2.0 * largest)
      cloud->fail("hi", fmt::format("expected a region wider than the largest sphere, 2 (mean_radius + "
                                    "radius_cutoff), along each axis, got lo = {}, hi = {}",
                                    format_vector(spec.lo), format_vector(spec.hi)));
  }
  spec.seed = static_cast<std::uint64_t>(cloud->integer_or("seed", kSeed, 1));
  spec.max_attempts_per_sphere = cloud->integer_or("max_attempts", kCheckEvery, 10000);

  for (const BodySpec& b : c.bodies) {
    if (b.name.rfind(p.name + "_", 0) == 0)
      cloud->fail("name", fmt::format("expected a prefix no [bodies.NAME] starts with, got \"{}\" (body \"{}\")",
                                      p.name, b.name));
  }
  solver::Cloud placed;
  try {
    placed = solver::random_cloud(spec);
  } catch (const std::exception& e) {
    cloud->fail("count", fmt::format("expected a count that fits in the region: {}", e.what()));
  }
  p.first_body = c.bodies.size();
  for (std::size_t k = 0; k < placed.centres.size(); ++k) {
    BodySpec b;
    b.name = fmt::format("{}_{}", p.name, k);
    b.shape = Shape::sphere;
    b.material = p.material;
    b.radius = placed.radii[k];
    b.mass = p.density * 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius;
    b.position = placed.centres[k];
    c.bodies.push_back(std::move(b));
  }
}

void read_stop(const Section& root, Case& c) {
  const auto stop = root.section_if("stop");
  if (!stop) {
    const kinds::Kind* kind = kinds::find(c.kind.name);
    if (kind != nullptr && kind->needs_stop)
      root.reader().fail(root.line(), "stop", fmt::format("expected a [stop] table for a {} test (kinetic_energy: "
                                                          "when the bed counts as settled)", kind->name));
    return;
  }
  stop->allow_only(kStopKeys);
  StopWhenSettled& s = c.stop;
  s.enabled = true;
  s.kinetic_energy = stop->number_or("kinetic_energy", kPositive, s.kinetic_energy);
  if (stop->has("kinetic_energy_relative")) {
    // physics.md eq. (90a): a fraction of the free spheres' M |g| r_mean, the energy scale of a bed
    // at rest under gravity, so that the criterion means the same at any g.
    if (stop->has("kinetic_energy"))
      stop->fail("kinetic_energy_relative", "expected either stop.kinetic_energy or stop.kinetic_energy_relative, not both");
    const double fraction = stop->number("kinetic_energy_relative", kPositive);
    double mass = 0.0, radii = 0.0;
    int spheres = 0;
    for (const BodySpec& b : c.bodies)
      if (b.motion == Motion::free && b.shape == Shape::sphere) {
        mass += b.mass;
        radii += b.radius;
        ++spheres;
      }
    const double scale = spheres > 0 ? mass * c.gravity.norm() * radii / spheres : 0.0;
    if (!(scale > 0.0))
      stop->fail("kinetic_energy_relative",
                 "expected free spheres under gravity (the scale M |g| r_mean of the fraction is 0)");
    s.kinetic_energy = fraction * scale;
  }
  s.min_time = stop->number_or("min_time", kNonNegative, s.min_time);
  if (s.min_time >= c.duration)
    stop->fail("min_time", fmt::format("expected a time >= 0 and < run.duration ({} s), got {}",
                                       format_number(c.duration), format_number(s.min_time)));
  s.check_every = stop->integer_or("check_every", kCheckEvery, s.check_every);
  s.hold_time = stop->number_or("hold_time", kNonNegative, s.hold_time);
}

}  // namespace demcheck::scenario_detail
