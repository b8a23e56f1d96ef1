// A settling bed (kind settling): its observables on hand-built frames, and a small bed poured
// through the solver that settles, stops early and is carried by its box. (A bed this small runs its
// loops on one thread, see solver/src/parallel.h; ParticleSystem.OneAndTwoThreadsGiveTheSameBits
// checks the bits with 1500 beads.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "harness/observe/observables.h"
#include "harness/run/solver_runner.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

BodySpec plate(const std::string& name, const Vec3& point, const Vec3& normal) {
  BodySpec b;
  b.name = name;
  b.shape = Shape::plate;
  b.motion = Motion::fixed;
  b.position = point;
  b.normal = normal;
  return b;
}

BodySpec sphere(const std::string& name, double radius, double mass, const Vec3& at) {
  BodySpec b;
  b.name = name;
  b.radius = radius;
  b.mass = mass;
  b.position = at;
  return b;
}

// A 2 x 3 box (floor at z = 0) with two spheres of radius 0.5, masses 1 and 2, g = 10 down.
Case box_case() {
  Case c;
  c.kind = TestKind{"settling"};
  c.container = true;
  c.gravity = Vec3(0, 0, -10);
  c.stop.enabled = true;
  c.stop.kinetic_energy = 1.0;
  c.stop.min_time = 0.5;
  c.bodies = {plate("floor", Vec3::Zero(), Vec3::UnitZ()),  plate("x0", Vec3::Zero(), Vec3::UnitX()),
              plate("x1", Vec3(2, 0, 0), -Vec3::UnitX()),  plate("y0", Vec3::Zero(), Vec3::UnitY()),
              plate("y1", Vec3(0, 3, 0), -Vec3::UnitY()),  sphere("a", 0.5, 1.0, Vec3(0.5, 0.5, 0.5)),
              sphere("b", 0.5, 2.0, Vec3(1.5, 0.5, 1.0))};
  return c;
}

Frame frame_of(const Case& c, double time) {
  Frame f;
  f.time = time;
  f.bodies.resize(c.bodies.size());
  for (std::size_t k = 0; k < c.bodies.size(); ++k) f.bodies[k].position = c.bodies[k].position;
  return f;
}

TEST(SettlingObservables, HandBuiltFrames) {
  Case c = box_case();
  c.stop.hold_time = 0.5;
  Trajectory t;
  // t = 0: a moves at 2 m/s and spins at 4 rad/s: KE = 1/2 1 4 + 1/2 (2/5 1 0.25) 16 = 2.8 J > 1 J.
  Frame moving = frame_of(c, 0.0);
  moving.bodies[5].velocity = Vec3(2, 0, 0);
  moving.bodies[5].angular_velocity = Vec3(0, 4, 0);
  // t = 1: settled (KE 1/2 2 0.25 = 0.25 J), b moving down at 0.5 m/s; t = 1.5: b moves up at 0.1.
  Frame settled = frame_of(c, 1.0);
  settled.bodies[6].velocity = Vec3(0, 0, -0.5);
  Frame held = frame_of(c, 1.5);
  held.bodies[6].velocity = Vec3(0, 0, 0.1);
  held.contacts.push_back({5, 6, 0, 1e-3});
  held.contacts.push_back({5, 0, 0, 1e-3});  // a sphere-plate contact does not count
  t.frames = {moving, settled, held};
  const Observables o = extract_observables(c, t);
  EXPECT_DOUBLE_EQ(o.values.at("settle_time"), 1.0);
  EXPECT_DOUBLE_EQ(o.values.at("kinetic_energy_end"), 0.5 * 2.0 * 0.01);
  // the plates' impulse over T = 0.5 s: dP - M g T = 2 (0.1 + 0.5) + 30 0.5 = 16.2 N s up; over M g T = 15
  EXPECT_DOUBLE_EQ(o.values.at("container_load_ratio"), 1.0 + 1.2 / 15.0);
  // volume-weighted centre height (equal volumes): (0.5 + 1.0)/2 = 0.75, twice that 1.5
  EXPECT_DOUBLE_EQ(o.values.at("bed_height"), 1.5);
  const double volume = 2.0 * 4.0 / 3.0 * std::numbers::pi * 0.125;
  EXPECT_DOUBLE_EQ(o.values.at("packing_fraction"), volume / (2.0 * 3.0 * 1.5));
  EXPECT_DOUBLE_EQ(o.values.at("coordination_number"), 1.0);  // 2 x 1 contact / 2 spheres
  EXPECT_DOUBLE_EQ(o.values.at("escaped"), 0.0);

  // b behind the wall x1; a never below the threshold: no settle time, no hold window
  t.frames[2].bodies[6].position.x() = 2.5;
  for (Frame& f : t.frames) f.bodies[5].velocity = Vec3(2, 0, 0);
  const Observables out = extract_observables(c, t);
  EXPECT_EQ(out.values.at("escaped"), 1.0);
  EXPECT_TRUE(std::isnan(out.values.at("settle_time")));
  EXPECT_TRUE(std::isnan(out.values.at("container_load_ratio")));
  EXPECT_EQ(out.notes.at("container_load_ratio"), "never settled: no hold window");
}

// 30 glass beads (the settling test's material: friction and rolling friction too) poured into a
// 3 x 3 mm box of five plates, under gravity, recorded every 500 steps and held for 0.02 s once at rest.
std::string small_bed() {
  return test::ScenarioText(test::kSettlingBed)
      .remove("test.case")
      .set("run.duration", "0.3")
      .add("run.record_every", "500")
      .set("stop.kinetic_energy", "1e-11")
      .add("stop.check_every", "500")
      .add("stop.hold_time", "0.02")
      .replace("[materials.glass]", "[gravity]\nmagnitude = 9.81\n\n[materials.glass]")
      .add("materials.glass.friction", "0.16")
      .add("materials.glass.rolling_friction", "0.09")
      .replace("normal = [0, 0, 1]\n",
               "normal = [0, 0, 1]\n"
               "[bodies.x0]\nshape = \"plate\"\nmaterial = \"glass\"\nposition = [0, 0, 0]\nnormal = [1, 0, 0]\n"
               "[bodies.x1]\nshape = \"plate\"\nmaterial = \"glass\"\nposition = [3e-3, 0, 0]\nnormal = [-1, 0, 0]\n"
               "[bodies.y0]\nshape = \"plate\"\nmaterial = \"glass\"\nposition = [0, 0, 0]\nnormal = [0, 1, 0]\n"
               "[bodies.y1]\nshape = \"plate\"\nmaterial = \"glass\"\nposition = [0, 3e-3, 0]\nnormal = [0, -1, 0]\n")
      .set("cloud.count", "30")
      .set("cloud.hi", "[3e-3, 3e-3, 9e-3]")
      .remove("cloud.seed");
}

TEST(SettlingBed, SettlesStopsEarlyAndTheBoxCarriesItsWeight) {
  const Case c = parse_scenario(small_bed(), "small_bed.toml").cases.at(0);
  const RunOutput one = run_solver(c);  // a settling test runs through the many-body path
  ASSERT_EQ(one.status, "ok") << one.log;
  EXPECT_TRUE(one.warnings.empty()) << one.warnings.front();
  const Observables o = extract_observables(c, one.trajectory);
  // Settled at the first check below 1e-11 J, then held for 0.02 s: well before 0.3 s.
  const double settled = o.values.at("settle_time");
  EXPECT_LT(settled, 0.25);
  EXPECT_NEAR(one.trajectory.frames.back().time, settled + 0.02, 1e-9);
  // At rest the box carries M g (Newton). A bed with kinetic energy E_0 at the start of the hold
  // window T and E_1 at its end moves its momentum by at most sqrt(2 M E_0) + sqrt(2 M E_1): the
  // ratio lies within that over M g T of 1. E_0 < 1e-11 J (the stop criterion); E_1 is measured
  // (the bed need not stay below the threshold while it is held; ~1e-2 here).
  double mass = 0.0;
  for (const BodySpec& b : c.bodies) mass += b.shape == Shape::sphere ? b.mass : 0.0;
  const double end_energy = o.values.at("kinetic_energy_end");
  ASSERT_LT(end_energy, 1e-9);  // still a bed at rest: far below a bead dropped by a diameter (1e-8 J)
  const double bound =
      (std::sqrt(2.0 * mass * 1e-11) + std::sqrt(2.0 * mass * end_energy)) / (mass * 9.81 * 0.02);
  EXPECT_NEAR(o.values.at("container_load_ratio"), 1.0, bound);
  EXPECT_EQ(o.values.at("escaped"), 0.0);
  // A random bed of spheres packs no denser than random close packing, 0.64; walls 3 diameters apart
  // loosen it well below random loose packing (0.55), but not to a cloud's 0.35.
  EXPECT_GT(o.values.at("packing_fraction"), 0.35);
  EXPECT_LT(o.values.at("packing_fraction"), 0.64);
}

}  // namespace
}  // namespace demcheck
