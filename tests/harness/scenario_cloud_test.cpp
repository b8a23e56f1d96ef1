// [cloud] and [stop] of scenario files: the cloud expands into seeded, non-overlapping spheres of the
// stated size distribution and density; bad input names the file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "support/scenario_errors.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

// The bed of 40 beads (its line numbers: support/scenarios.h).
constexpr std::string_view kBed = test::kSettlingBed;

// kBed with one exact text replaced (the text must occur exactly once).
std::string edited(std::string_view from, std::string_view to) {
  return test::ScenarioText(kBed).replace(from, to).str();
}

std::string error_of(const std::string& text) { return test::error_of(text, "bed.toml"); }

TEST(ScenarioCloud, ExpandsIntoSeededNonOverlappingSpheres) {
  const Scenario s = parse_scenario(kBed, "bed.toml");
  ASSERT_EQ(s.cases.size(), 1u);
  const Case& c = s.cases[0];
  EXPECT_EQ(c.kind, TestKind{"settling"});
  EXPECT_TRUE(c.container);
  ASSERT_EQ(c.bodies.size(), 41u);  // the floor, then the cloud
  EXPECT_EQ(c.bodies[0].name, "floor");
  EXPECT_EQ(c.cloud.first_body, 1u);
  for (std::size_t k = 1; k < c.bodies.size(); ++k) {
    const BodySpec& b = c.bodies[k];
    EXPECT_EQ(b.name, "bead_" + std::to_string(k - 1));
    EXPECT_EQ(b.material, "glass");
    EXPECT_EQ(b.motion, Motion::free);
    EXPECT_LE(std::abs(b.radius - 0.5e-3), 0.1e-3);
    // m = rho 4/3 pi r^3, rho = 2500 kg/m^3
    EXPECT_DOUBLE_EQ(b.mass, 2500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3));
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(b.position[a] - b.radius, 0.0);
      EXPECT_LE(b.position[a] + b.radius, (a == 2 ? 8e-3 : 4e-3));
    }
    for (std::size_t j = 1; j < k; ++j)
      EXPECT_GE((b.position - c.bodies[j].position).norm(), b.radius + c.bodies[j].radius) << k << " " << j;
  }
  // The same seed gives the same cloud; another seed another one.
  const Scenario again = parse_scenario(kBed, "bed.toml");
  const Scenario other = parse_scenario(edited("seed = 7", "seed = 8"), "bed.toml");
  for (std::size_t k = 1; k < c.bodies.size(); ++k) {
    EXPECT_EQ(again.cases[0].bodies[k].position, c.bodies[k].position);
    EXPECT_EQ(again.cases[0].bodies[k].radius, c.bodies[k].radius);
  }
  EXPECT_NE(other.cases[0].bodies[1].position, c.bodies[1].position);
}

TEST(ScenarioCloud, StopSection) {
  const Case c = parse_scenario(kBed, "bed.toml").cases[0];
  EXPECT_TRUE(c.stop.enabled);
  EXPECT_EQ(c.stop.kinetic_energy, 1e-9);
  EXPECT_EQ(c.stop.min_time, 0.01);
  EXPECT_EQ(c.stop.check_every, 100);
  const Case equal = parse_scenario(edited("radius_std = 0.05e-3\nradius_cutoff = 0.1e-3\n", ""), "bed.toml").cases[0];
  for (std::size_t k = 1; k < equal.bodies.size(); ++k) EXPECT_EQ(equal.bodies[k].radius, 0.5e-3);
}

TEST(ScenarioCloud, BadInput) {
  EXPECT_EQ(error_of(edited("count = 40", "count = 4000")),
            "bed.toml:26: cloud.count: expected a count that fits in the region: random_cloud: no room for sphere "
            "59 of 4000 after 10000 attempts: the region is too full");
  EXPECT_EQ(error_of(edited("[stop]\nkinetic_energy = 1e-9\nmin_time = 0.01\n", "")),
            "bed.toml:1: stop: expected a [stop] table for a settling test (kinetic_energy: when the bed counts as "
            "settled)");
  EXPECT_EQ(error_of(edited("min_time = 0.01", "min_time = 0.5")),
            "bed.toml:12: stop.min_time: expected a time >= 0 and < run.duration (0.5 s), got 0.5");
  EXPECT_EQ(error_of(edited("material = \"glass\"\ndensity", "material = \"glas\"\ndensity")),
            "bed.toml:27: cloud.material: expected the name of a [materials.NAME] table (one of glass), got "
            "\"glas\"; did you mean glass?");
  EXPECT_EQ(error_of(edited("radius_cutoff = 0.1e-3\n", "")),
            "bed.toml:25: cloud.radius_cutoff: missing required key; expected a number > 0 (the normal distribution of radii is "
            "cut at mean +- cutoff)");
  EXPECT_EQ(error_of(edited("radius_cutoff = 0.1e-3", "radius_cutoff = 0.6e-3")),
            "bed.toml:31: cloud.radius_cutoff: expected a cutoff below mean_radius (0.0005), so that every radius "
            "is > 0, got 0.0006");
  EXPECT_EQ(error_of(edited("hi = [4e-3, 4e-3, 8e-3]", "hi = [1e-3, 4e-3, 8e-3]")),
            "bed.toml:33: cloud.hi: expected a region wider than the largest sphere, 2 (mean_radius + "
            "radius_cutoff), along each axis, got lo = [0, 0, 0], hi = [0.001, 0.004, 0.008]");
  EXPECT_EQ(error_of(edited("count = 40", "count = 0")),
            "bed.toml:26: cloud.count: expected an integer in [1, 1000000], got 0");
  EXPECT_EQ(error_of(edited("[bodies.floor]", "[bodies.bead_wall]")),
            "bed.toml:25: cloud.name: expected a prefix no [bodies.NAME] starts with, got \"bead\" (body "
            "\"bead_wall\")");
}

}  // namespace
}  // namespace demcheck
