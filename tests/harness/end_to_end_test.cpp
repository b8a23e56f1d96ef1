// End to end: the bundled scenario files through parser, solver, observables and closed forms, one
// case per test at a coarse time step, and the dt sweeps that show the integrator's order.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "harness/kinds/kinds.h"
#include "harness/observe/observables.h"
#include "harness/scenario/scenario.h"
#include "harness/report/case_outputs.h"
#include "harness/run/run_cases.h"
#include "support/paths.h"

namespace demcheck {
namespace {

std::string scenario_path(const std::string& name) { return test::bundled_scenario(name); }

// The case of `file` with this model and label, its time step replaced by `dt` (record_every scaled so
// that the recorded frames keep their spacing where it matters, never below 1).
Case case_of(const std::string& file, NormalModel model, const std::string& label, double dt) {
  const Scenario s = load_scenario(scenario_path(file));
  for (const Case& c : s.cases) {
    if (c.model != model || c.label != label) continue;
    Case coarse = c;
    coarse.record_every = std::max(1, static_cast<int>(std::lround(c.record_every * c.dt / dt)));
    coarse.dt = dt;
    return coarse;
  }
  ADD_FAILURE() << file << ": no case " << label << " for " << to_string(model);
  return {};
}

Observables observe(const Case& c) {
  const RunOutput out = run_solver(c);
  EXPECT_EQ(out.status, "ok") << out.log;
  return extract_observables(c, out.trajectory);
}

double expected(const Case& c, const std::string& metric) { return kinds::predict(c).at(metric).value; }

// Coarse time step of the end-to-end cases: 4x the scenarios' 1e-5 s, still below t_c/15 of every
// contact here (the shortest, Hertz sphere-sphere at 2 m/s, lasts 16.7 ms: t_c/15 = 1.1e-3 s).
constexpr double kCoarseDt = 4e-5;

TEST(EndToEnd, NormalImpactHookeAndHertz) {
  for (NormalModel m : {NormalModel::hooke, NormalModel::hertz}) {
    const Case c = case_of("3_normal_impact.toml", m, "e=0.500", kCoarseDt);
    // The dt sweep below shows |e' - e| ~ 1e-4 at 1e-5 s, first order in dt: 4x that here, < 1e-3.
    EXPECT_NEAR(observe(c).values.at("e_out"), 0.5, 1e-3) << to_string(m);
  }
}

TEST(EndToEnd, FloresFallsBelowTheInputRestitution) {
  // Flores' hysteresis damping is accurate only for e > 0.8 (Flores 2011; the paper's finding): at
  // e = 0.5 the measured e' lies below e by more than the integration error (Chrono: 0.470).
  const Case c = case_of("3_normal_impact.toml", NormalModel::flores, "e=0.500", kCoarseDt);
  const double e_out = observe(c).values.at("e_out");
  EXPECT_LT(e_out, 0.49);
  EXPECT_GT(e_out, 0.44);
}

TEST(EndToEnd, HertzElasticImpactContactTimeAndOverlap) {
  const Case c = case_of("3_normal_impact.toml", NormalModel::hertz, "e=1.000", kCoarseDt);
  const Observables o = observe(c);
  // physics.md sec. 7.3: within 1% of the Hertz closed forms.
  EXPECT_NEAR(o.values.at("contact_time") / expected(c, "contact_time"), 1.0, 1e-2);
  EXPECT_NEAR(o.values.at("max_overlap") / expected(c, "max_overlap"), 1.0, 1e-2);
}

TEST(EndToEnd, ObliqueImpactInTheSlidingRegime) {
  const Case c = case_of("4_oblique_impact.toml", NormalModel::hertz, "phi=70.0", kCoarseDt);
  const Observables o = observe(c);
  // physics.md sec. 7.4: omega' = 3 rad/s and e_t = 1 - 0.6/tan(70 deg) within 1e-3 relative.
  EXPECT_NEAR(o.values.at("omega_out"), 3.0, 3e-3);
  EXPECT_NEAR(o.values.at("e_t"), 1.0 - 0.6 / std::tan(70.0 * M_PI / 180.0), 1e-3);
  EXPECT_EQ(o.values.at("slid_throughout"), 1.0);
}

TEST(EndToEnd, ObliqueImpactBelowTheThresholdSticks) {
  // At 30 deg the rigid-body contact rolls; a compliant one does not slide throughout either.
  const Case c = case_of("4_oblique_impact.toml", NormalModel::hertz, "phi=30.0", kCoarseDt);
  const Observables o = observe(c);
  EXPECT_EQ(o.values.at("slid_throughout"), 0.0);
  EXPECT_LT(o.values.at("omega_out"), 3.0 * std::tan(30.0 * M_PI / 180.0) / std::tan(64.54 * M_PI / 180.0) * 1.5);
}

TEST(EndToEnd, SlidingBox) {
  const Case c = case_of("5_sliding.toml", NormalModel::hertz, "box v0=5", kCoarseDt);
  // physics.md sec. 7.5: |d - 2.5484| < 1e-3 m.
  EXPECT_NEAR(observe(c).values.at("distance"), 2.54842, 1e-3);
}

TEST(EndToEnd, RollingStops) {
  const Case c = case_of("6_rolling.toml", NormalModel::hooke, "v0=1", kCoarseDt);
  const Observables o = observe(c);
  // Issue 2: stop time within 2% of the rigid-body closed form 0.5097 s; torque constant within 1%.
  EXPECT_NEAR(o.values.at("stop_time") / 0.509684, 1.0, 2e-2);
  EXPECT_NEAR(o.values.at("rolling_torque_mean"), 0.981, 0.981e-2);
  EXPECT_LT(o.values.at("rolling_torque_spread"), 1e-2);
}

TEST(EndToEnd, SpinningStopsAndHookeSpinsLonger) {
  const Case hooke = case_of("7_spinning.toml", NormalModel::hooke, "w0=1", kCoarseDt);
  const Case hertz = case_of("7_spinning.toml", NormalModel::hertz, "w0=1", kCoarseDt);
  const Observables a = observe(hooke), b = observe(hertz);
  EXPECT_NEAR(a.values.at("spin_stop_time") / expected(hooke, "spin_stop_time"), 1.0, 2e-2);
  EXPECT_NEAR(b.values.at("spin_stop_time") / expected(hertz, "spin_stop_time"), 1.0, 2e-2);
  // The paper: Hooke's smaller overlap gives a lower spinning torque.
  EXPECT_LT(a.values.at("spin_torque_mean"), b.values.at("spin_torque_mean"));
}

TEST(EndToEnd, StackComesToRestInLine) {
  Case c = case_of("1_stack.toml", NormalModel::hooke, "5 spheres", kCoarseDt);
  const Observables o = observe(c);
  EXPECT_LT(o.values.at("lateral_drift_max"), 1e-9);
  EXPECT_LT(o.values.at("spin_max"), 1e-9);
  EXPECT_NEAR(o.values.at("overlap_plate_s1") / expected(c, "overlap_plate_s1"), 1.0, 1e-6);
}

TEST(EndToEnd, CohesionHoldsAndLetsGo) {
  const Case hold = case_of("2_cohesion.toml", NormalModel::hertz, "g=8.0", kCoarseDt);
  const Observables o = observe(hold);
  EXPECT_EQ(o.values.at("held"), 1.0);
  EXPECT_NEAR(o.values.at("settled_elastic_force"), 2.0, 1e-3);  // physics.md sec. 7.2
  EXPECT_NEAR(o.values.at("settled_net_force"), -8.0, 1e-3);
  const Case pull = case_of("2_cohesion.toml", NormalModel::hertz, "g=12.0", kCoarseDt);
  EXPECT_EQ(observe(pull).values.at("held"), 0.0);
}

// The dt sweep (as Jolt's tests rerun a case over several steps): halving dt must shrink the error at
// the integrator's order. Semi-implicit Euler is first order for the dissipative forces, so the
// observed order log2(err(2 dt) / err(dt)) must be at least ~1.
double observed_order(double error_coarse, double error_fine) { return std::log2(error_coarse / error_fine); }

// The contact's entry and exit fall between steps, so a single run's e' error carries a sawtooth in
// that phase (Hooke's dashpot force -g_n v_n does not vanish at zero overlap: the last partial step
// adds up to g_n v dt of impulse). The sweep therefore averages e' - e over kPhases entry times spread
// evenly over one step; that mean falls at the integrator's order.
double phase_averaged_error(NormalModel model, double dt) {
  constexpr int kPhases = 16;
  double sum = 0.0;
  for (int k = 0; k < kPhases; ++k) {
    Case c = case_of("3_normal_impact.toml", model, "e=0.101", dt);
    // The spheres approach at 2 m/s: moving each out by dt k / kPhases delays the entry by k/kPhases of a step.
    const double shift = dt * k / kPhases;
    c.bodies[0].position.z() -= shift;
    c.bodies[1].position.z() += shift;
    sum += observe(c).values.at("e_out") - c.sweep_value;
  }
  return sum / kPhases;
}

TEST(DtSweep, NormalImpactRestitutionConvergesAtFirstOrder) {
  for (NormalModel m : {NormalModel::hooke, NormalModel::hertz}) {
    std::vector<double> errors;
    for (double dt : {8e-5, 4e-5, 2e-5, 1e-5}) errors.push_back(std::abs(phase_averaged_error(m, dt)));
    for (std::size_t k = 1; k < errors.size(); ++k) {
      // Measured here: Hooke 1.38e-3, 7.62e-4, 3.76e-4, 1.83e-4 (orders 0.86, 1.02, 1.04); Hertz
      // 1.11e-3 -> 1.40e-4 (order 1.00 at every halving).
      EXPECT_GT(observed_order(errors[k - 1], errors[k]), 0.8) << to_string(m) << " dt step " << k << ": " << errors[k - 1] << " -> " << errors[k];
      EXPECT_LT(observed_order(errors[k - 1], errors[k]), 1.5) << to_string(m) << " dt step " << k;
    }
  }
}

TEST(DtSweep, SlidingDistanceConverges) {
  std::vector<double> errors;
  for (double dt : {8e-5, 4e-5, 2e-5, 1e-5}) {
    const Case c = case_of("5_sliding.toml", NormalModel::hooke, "box v0=5", dt);
    errors.push_back(std::abs(observe(c).values.at("distance") - 25.0 / (2.0 * 0.5 * 9.81)));
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    EXPECT_LT(errors[k], errors[k - 1]) << "dt step " << k;
    EXPECT_GT(observed_order(errors[k - 1], errors[k]), 0.9) << "dt step " << k;
  }
}

}  // namespace
}  // namespace demcheck
