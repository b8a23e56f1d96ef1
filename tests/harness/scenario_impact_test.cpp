// impact = { speed, angle_deg }: the velocity has magnitude `speed` at `angle_deg` from the normal
// towards the partner (into a plate, or along the line of centres), whatever the partner's place.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "support/scenario_errors.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

using test::ScenarioText;

// kSphereOnPlate with the ball's velocity (line 20) replaced by `impact`.
std::string with_impact(std::string_view impact) {
  return ScenarioText(test::kSphereOnPlate).replace("velocity = [0, 0, -1]", impact).str();
}

using test::error_of;

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

void expect_near(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-12) << k << ": " << a.transpose() << " vs " << b.transpose();
}

TEST(ScenarioImpactSpeed, IntoAPlateWithTheDefaultTangent) {
  // The plate's normal is +z: n = -z; the axis least aligned with n is x.
  const Scenario s = parse_scenario(with_impact("impact = { speed = 3.9, angle_deg = 30 }"), "i.toml");
  const Vec3 v = s.cases[0].bodies[0].velocity;
  expect_near(v, 3.9 * Vec3(std::sin(rad(30)), 0, -std::cos(rad(30))));
  EXPECT_NEAR(v.norm(), 3.9, 1e-12);
}

TEST(ScenarioImpactSpeed, AGivenTangentLosesItsNormalComponent) {
  const Scenario s =
      parse_scenario(with_impact("impact = { speed = 2, angle_deg = 45, tangent = [0, 1, 1], partner = \"floor\" }"),
                     "i.toml");
  expect_near(s.cases[0].bodies[0].velocity, 2.0 * Vec3(0, std::sqrt(0.5), -std::sqrt(0.5)));
}

TEST(ScenarioImpactSpeed, TowardsASphereAlongTheLineOfCentres) {
  // The partner sits off every axis: n = (1, 1, 0)/sqrt 2, and z is the axis least aligned with it.
  const std::string text = ScenarioText(test::kSpheresHeadOn)
                               .replace("velocity = [0, 0, 1.0]", "impact = { speed = 1.5, angle_deg = 20 }")
                               .replace("position = [0, 0, 0.5025]", "position = [1, 1, -0.5025]")
                               .str();
  const Scenario s = parse_scenario(text, "i.toml");
  const Vec3 n = Vec3(1, 1, 0).normalized();
  expect_near(s.cases[0].bodies[0].velocity, 1.5 * (std::cos(rad(20)) * n + std::sin(rad(20)) * Vec3::UnitZ()));
  expect_near(s.cases[0].bodies[1].velocity, Vec3(0, 0, -1));  // the partner keeps its own velocity
}

TEST(ScenarioImpactSpeed, AnAngleSweepKeepsTheSpeed) {
  const std::string text =
      ScenarioText(with_impact("impact = { speed = 3.9, angle_deg = 10 }"))
          .append("[sweep]\nname = \"phi\"\ntarget = \"bodies.ball.impact.angle_deg\"\nvalues = [0, 30, 60, 85]\n")
          .str();
  const Scenario s = parse_scenario(text, "i.toml");
  ASSERT_EQ(s.cases.size(), 8u);
  for (const Case& c : s.cases) {
    const Vec3 v = c.bodies[0].velocity;
    EXPECT_NEAR(v.norm(), 3.9, 1e-12) << c.label;
    EXPECT_NEAR(std::atan2(v.x(), -v.z()), rad(c.sweep_value), 1e-12) << c.label;
  }
}

TEST(ScenarioImpactSpeed, BadInput) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {with_impact("impact = { speed = 1, normal_speed = 1, angle_deg = 30 }"),
       "bad.toml:20: bodies.ball.impact.normal_speed: expected either speed (line 20) or normal_speed, not both"},
      {with_impact("impact = { speed = 1, angle_deg = 30, partner = \"flor\" }"),
       "bad.toml:20: bodies.ball.impact.partner: expected the name of another body (one of floor), got \"flor\"; "
       "did you mean floor?"},
      {with_impact("impact = { speed = 1, angle_deg = 30, partner = \"floor\", normal = [0, 0, -1] }"),
       "bad.toml:20: bodies.ball.impact.partner: expected either normal (line 20) or partner, not both"},
      {with_impact("impact = { speed = 1, angle_deg = 30, tangent = [0, 0, 2] }"),
       "bad.toml:20: bodies.ball.impact.tangent: expected a direction not parallel to the normal [0, 0, -1], got "
       "[0, 0, 1]"},
      {with_impact("impact = { normal_speed = 1, angle_deg = 30, normal = [0, 0, -1], tangent = [1, 0, 0], "
                   "partner = \"floor\" }"),
       "bad.toml:20: bodies.ball.impact.partner: not used with normal_speed (normal and tangent are given); "
       "remove it, or give speed"},
      {with_impact("impact = { speed = -1, angle_deg = 30 }"),
       "bad.toml:20: bodies.ball.impact.speed: expected a number > 0, got -1"},
      {with_impact("impact = { speed = 1, angle_deg = 90 }"),
       "bad.toml:20: bodies.ball.impact.angle_deg: expected a number in [0, 90), got 90"},
      {ScenarioText(with_impact("impact = { speed = 1, angle_deg = 30 }"))
           .append("[bodies.wall]\nshape = \"plate\"\nmaterial = \"bead\"\nposition = [1, 0, 0]\nnormal = [-1, 0, 0]\n")
           .str(),
       "bad.toml:20: bodies.ball.impact.partner: missing required key; expected the name of the body it hits (one "
       "of floor, wall), or normal"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(error_of(text), message) << text;
}

}  // namespace
}  // namespace demcheck
