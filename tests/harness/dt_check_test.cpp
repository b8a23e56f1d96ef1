// The time-step check (physics.md sec. 6.3): a warning when dt exceeds t_c/15 of the stiffest contact
// the case can have, undamped, at its fastest approach.
#include <gtest/gtest.h>

#include <string>

#include "harness/run/solver_runner.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

bool warns_about_dt(const std::string& text) {
  const Scenario s = parse_scenario(text, "dt.toml");
  for (const Case& c : s.cases) {
    const RunOutput run = run_solver(c);
    for (const std::string& w : run.warnings)
      if (w.find("t_c/15") != std::string::npos) return true;
  }
  return false;
}

// Hertz sphere on a plate: t_c = 22.0 ms at v_c = 1 m/s (t_c/15 = 1.47 ms), 12.1 ms at 20 m/s
// (2.8682657 (M^2/(R E*^2 v))^(1/5) with M = 1, R = 0.5, E* = 274725 Pa: 20^(-1/5) = 0.549), so
// t_c/15 = 0.80 ms: a 1 ms step is too coarse for the 20 m/s impact (e' is off there).
TEST(DtCheck, FastHertzImpactAtItsOwnSpeed) {
  const test::ScenarioText slow = test::ScenarioText(test::kSphereOnPlate)
                                      .set("run.models", "[\"hertz\"]")
                                      .set("run.dt", "1e-3")
                                      .set("bodies.ball.position", "[0, 0, 0.52]");
  EXPECT_FALSE(warns_about_dt(test::ScenarioText(slow).str()));
  EXPECT_TRUE(warns_about_dt(test::ScenarioText(slow).set("bodies.ball.velocity", "[0, 0, -20]").str()));
}

// Hooke e = 0 at rest on a plate: damped, the contact would last 270 ms (t_c/15 = 18 ms); the
// spring's own half period pi sqrt(M/k_n) is 23.5 ms (t_c/15 = 1.57 ms). A 5 ms step is too coarse.
TEST(DtCheck, DampedHookeContactUsesItsUndampedPeriod) {
  const std::string resting = test::ScenarioText(test::kSphereOnPlate)
                                  .set("run.models", "[\"hooke\"]")
                                  .set("run.dt", "5e-3")
                                  .set("materials.bead.restitution", "0.0")
                                  .set("bodies.ball.position", "[0, 0, 0.5]")
                                  .set("bodies.ball.velocity", "[0, 0, 0]")
                                  .str();
  EXPECT_TRUE(warns_about_dt(resting));
}

}  // namespace
}  // namespace demcheck
