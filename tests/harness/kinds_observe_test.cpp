// The kinds' observables on trajectories of the solver, where the geometry of a case may be anything
// the scenario format allows.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "harness/kinds/kinds.h"
#include "harness/observe/observables.h"
#include "harness/run/solver_runner.h"
#include "harness/scenario/scenario.h"
#include "support/paths.h"
#include "support/files.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

using test::read_text;

// A sphere dropped on a plate at 1 m/s from 5 mm above it, Hertz, e = 0.5; the plate's position is
// `plate_position` (any point of its plane z = 0).
Observables impact_on_plate_at(const std::string& plate_position) {
  const Scenario s = parse_scenario(test::ScenarioText(test::kSphereOnPlate)
                                        .set("run.models", "[\"hertz\"]")
                                        .set("run.duration", "0.05")
                                        .set("bodies.ball.position", "[0, 0, 0.505]")
                                        .set("bodies.floor.position", plate_position)
                                        .str(),
                                    "plate.toml");
  const RunOutput run = run_solver(s.cases.at(0));
  EXPECT_EQ(run.status, "ok") << run.log;
  return extract_observables(s.cases.at(0), run.trajectory);
}

// physics.md sec. 7.3: the gap to a plate is measured from its plane, not from its position.
TEST(NormalImpactObservables, PlateAnywhereInItsPlane) {
  const Observables at_origin = impact_on_plate_at("[0, 0, 0]");
  const Observables elsewhere = impact_on_plate_at("[5, -3, 0]");
  ASSERT_TRUE(std::isfinite(at_origin.values.at("contact_time")));
  EXPECT_GT(at_origin.values.at("max_overlap"), 1e-3);
  EXPECT_EQ(elsewhere.values.at("contact_time"), at_origin.values.at("contact_time"));
  EXPECT_EQ(elsewhere.values.at("max_overlap"), at_origin.values.at("max_overlap"));
  EXPECT_EQ(elsewhere.values.at("e_out"), at_origin.values.at("e_out"));
  EXPECT_GT(at_origin.values.at("peak_normal_force"), 10.0);
  EXPECT_EQ(elsewhere.values.at("peak_normal_force"), at_origin.values.at("peak_normal_force"));
}

// physics.md eq. (22): Flores' v_o is the impact's own speed, so an impact slower than v_c returns the
// e' of the law's own curve, eq. (71a): 0.4704448 at e = 0.5 (analytic_test pins it). With v_o floored
// at v_c (Chrono's rule) the same impact at v_c / 4 is damped a quarter as much and returns more than e.
TEST(NormalImpactObservables, FloresSlowImpactFollowsItsOwnCurve) {
  for (const char* rule : {"approach", "floored_at_vc"}) {
    const Scenario s = parse_scenario(test::ScenarioText(test::kSphereOnPlate)
                                          .set("run.models", "[\"flores\"]")
                                          .set("run.duration", "0.08")
                                          .add("run.characteristic_velocity", "2.0")
                                          .add("run.flores_impact_speed", std::string("\"") + rule + "\"")
                                          .set("bodies.ball.position", "[0, 0, 0.5005]")
                                          .set("bodies.ball.velocity", "[0, 0, -0.5]")
                                          .str(),
                                      "flores.toml");
    const RunOutput run = run_solver(s.cases.at(0));
    ASSERT_EQ(run.status, "ok") << run.log;
    const double e_out = extract_observables(s.cases.at(0), run.trajectory).values.at("e_out");
    if (std::string(rule) == "approach") EXPECT_NEAR(e_out, 0.4704448, 1e-5);
    else EXPECT_GT(e_out, 0.5);
  }
}

// physics.md eq. (69a): the largest recorded normal force of an elastic Hertz impact is the closed
// form's, read from the contacts of the frames.
TEST(NormalImpactObservables, LargestNormalForceOfAnElasticImpact) {
  const Scenario s = parse_scenario(test::ScenarioText(test::kSphereOnPlate)
                                        .set("run.models", "[\"hertz\"]")
                                        .set("run.duration", "0.05")
                                        .set("materials.bead.restitution", "1.0")
                                        .set("bodies.ball.position", "[0, 0, 0.505]")
                                        .str(),
                                    "plate.toml");
  const Case& c = s.cases.at(0);
  const RunOutput run = run_solver(c);
  ASSERT_EQ(run.status, "ok") << run.log;
  const Observables o = extract_observables(c, run.trajectory);
  const kinds::Expectations p = kinds::predict(c);
  ASSERT_TRUE(p.count("peak_normal_force"));
  EXPECT_GT(o.values.at("peak_normal_force"), 0.0);
  // dt = 1e-5 against t_c = 0.019 s: the peak is read within 1e-3
  EXPECT_NEAR(o.values.at("peak_normal_force") / p.at("peak_normal_force").value, 1.0, 1e-3);
}

// physics.md eq. (76): a head-on impact has no tangent, and a rotated copy's round-off (1e-16 of the
// speed) must not make one: e_t, v_t_out and omega_out_signed stay NaN.
TEST(ObliqueImpactObservables, HeadOnImpactHasNoTangentialRestitution) {
  const Scenario s = parse_scenario(test::ScenarioText(test::kSphereOnPlate)
                                        .replace("name = \"normal_impact\"", "name = \"head_on\"\nkind = \"oblique_impact\"")
                                        .set("run.models", "[\"hertz\"]")
                                        .set("run.duration", "0.05")
                                        .set("bodies.ball.position", "[0, 0, 0.505]")
                                        .set("bodies.ball.velocity", "[2e-16, 0, -1]")
                                        .str(),
                                    "head_on.toml");
  const RunOutput run = run_solver(s.cases.at(0));
  ASSERT_EQ(run.status, "ok") << run.log;
  const Observables o = extract_observables(s.cases.at(0), run.trajectory);
  EXPECT_TRUE(std::isnan(o.values.at("e_t")));
  EXPECT_TRUE(std::isnan(o.values.at("v_t_out")));
  EXPECT_TRUE(std::isfinite(o.values.at("e_n")));
}

// physics.md eqs. (77a), (78a): a slow box stops at the stop speed, and the closed form says when.
// Against v0 / (mu g) (the rest at v = 0) the box at 0.02 m/s reads 5% early.
TEST(SlidingObservables, SlowBoxStopsWhereTheClosedFormSays) {
  Scenario s = load_scenario(test::bundled_scenario("5_sliding.toml"));
  Case c = s.cases.at(0);
  c.bodies.at(0).velocity = Vec3(0.02, 0.0, 0.0);
  // A stiff block (E = 0.5 GPa): its tangential springs load to the Coulomb limit in a few
  // microseconds, so the slide is the rigid one the closed form describes.
  for (auto& [name, material] : c.materials) material.young = 0.5e9;
  c.duration = 0.02;
  c.record_every = 1;
  const RunOutput run = run_solver(c);
  ASSERT_EQ(run.status, "ok") << run.log;
  const Observables o = extract_observables(c, run.trajectory);
  const kinds::Expectations e = kinds::predict(c);
  const double at_rest = 0.02 / (0.5 * 9.81);  // (78): 4.077 ms
  EXPECT_NEAR(e.at("stop_time").value, (0.02 - 1e-3) / (0.5 * 9.81), 1e-15);  // (78a): 3.873 ms
  EXPECT_NEAR(o.values.at("stop_time"), e.at("stop_time").value, 1e-2 * e.at("stop_time").value);
  EXPECT_GT(std::abs(o.values.at("stop_time") - at_rest), 3e-2 * at_rest);
}

// physics.md sec. 7.4, eq. (76): omega' reaches its plateau only where the contact slides throughout,
// so the onset of full sliding comes at or before the saturation of omega'. A damped contact (e = 0.5,
// the paper's spring-only reset) ends with a short attraction whose steps the clip lets through;
// counted, they put the Hertz onset at 61 deg, one degree after omega' saturated at 60.
TEST(ObliqueImpactObservables, DampedOnsetOfFullSlidingBeforeOmegaSaturates) {
  std::string text = read_text(test::bundled_scenario("4b_oblique_impact_damped.toml"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("coulomb_reset = \"spring_and_dashpot\"", "coulomb_reset = \"spring\"");
  replace("ranges = [ { from = 5, to = 85, step = 10 } ]", "ranges = [ { from = 50, to = 70, step = 1 } ]");
  const Scenario s = parse_scenario(text, "damped.toml");
  std::vector<const Case*> cases;
  std::vector<Observables> observed;
  for (const Case& c : s.cases)
    if (c.model == NormalModel::hertz) {
      const RunOutput run = run_solver(c);
      ASSERT_EQ(run.status, "ok") << run.log;
      cases.push_back(&c);
      observed.push_back(extract_observables(c, run.trajectory));
    }
  std::vector<const Observables*> per_case;
  for (const Observables& o : observed) per_case.push_back(&o);
  const Observables sweep = extract_sweep_observables(cases, per_case);
  const double onset = sweep.values.at("onset_full_sliding_deg");
  const double saturation = sweep.values.at("omega_saturation_deg");
  EXPECT_LE(onset, saturation + 1e-9) << "onset " << onset << ", saturation " << saturation;
  EXPECT_EQ(onset, 59.0);
}

// physics.md eq. (81a): with mu_r >= mu the rolling resistance holds the spin at zero, the sphere
// slides to rest, its slip ends as it stops, and the resisting torque is the friction torque mu r m g.
TEST(RollingObservables, RollingFrictionAboveFrictionSlidesToRest) {
  const Scenario s = load_scenario(test::bundled_scenario("6_rolling.toml"));
  for (const Case& scenario_case : s.cases) {
    Case c = scenario_case;
    for (auto& [name, material] : c.materials) material.rolling_friction = 0.4;  // mu = 0.3
    const RunOutput run = run_solver(c);
    ASSERT_EQ(run.status, "ok") << run.log;
    const Observables o = extract_observables(c, run.trajectory);
    const kinds::Expectations e = kinds::predict(c);
    const std::string model = to_string(c.model);
    ASSERT_TRUE(std::isfinite(o.values.at("slip_end_time"))) << model;
    EXPECT_EQ(o.values.at("slip_end_time"), o.values.at("stop_time")) << model;
    // The scenario's own tolerances: 2e-2 for the times, 1e-2 for the torque.
    EXPECT_NEAR(o.values.at("stop_time"), e.at("stop_time").value, 2e-2 * e.at("stop_time").value) << model;
    EXPECT_NEAR(o.values.at("slip_end_time"), e.at("slip_end_time").value, 2e-2 * e.at("slip_end_time").value) << model;
    EXPECT_NEAR(e.at("rolling_torque_mean").value, 0.3 * 0.5 * 1.0 * 9.81, 1e-12) << model;
    EXPECT_NEAR(o.values.at("rolling_torque_mean"), e.at("rolling_torque_mean").value,
                1e-2 * e.at("rolling_torque_mean").value) << model;
  }
}

}  // namespace
}  // namespace demcheck
