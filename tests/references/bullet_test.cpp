// The Bullet reference (references/bullet): its configuration, and the rigid-body closed forms of
// physics.md sec. 7 that an impulse-based rigid solver must reproduce. Scenario cases are shortened (settling,
// duration) so that the whole file runs in a few seconds.
#include <gtest/gtest.h>

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "demcheck/bullet/bullet.h"
#include "demcheck/bullet/world.h"
#include "harness/observe/observables.h"
#include "harness/scenario/scenario.h"
#include "support/paths.h"

namespace demcheck::bullet {
namespace {

constexpr double g = 9.81;

Case scenario_case(const std::string& file, const std::string& label, NormalModel model = NormalModel::hertz) {
  const Scenario s = test::load_bundled(file);
  for (const Case& c : s.cases)
    if (c.label == label && c.model == model) return c;
  ADD_FAILURE() << "no case " << label << " in " << file;
  return {};
}

Observables observe(const Case& c) {
  const RunOutput out = run_case(c);
  EXPECT_EQ(out.status, "ok") << out.log;
  return extract_observables(c, out.trajectory);
}

// Steps a world until its first contact point is solved; returns that point (nullptr if none).
const btManifoldPoint* first_contact(CaseWorld& world, long max_steps) {
  for (long n = 0; n < max_steps; ++n) {
    world.step();
    btDispatcher* dispatcher = world.world().getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      for (int p = 0; p < manifold->getNumContacts(); ++p)
        if (manifold->getContactPoint(p).getDistance() <= 0.0) return &manifold->getContactPoint(p);
    }
  }
  return nullptr;
}

TEST(BulletConfiguration, ThresholdsAndDeactivation) {
  const Case c = scenario_case("4_oblique_impact.toml", "phi=70.0");
  CaseWorld world(c);
  const btContactSolverInfo& info = world.world().getSolverInfo();
  EXPECT_EQ(info.m_splitImpulsePenetrationThreshold, 0.0);
  EXPECT_EQ(info.m_restitutionVelocityThreshold, 0.0);
  EXPECT_TRUE(info.m_splitImpulse);  // the split stays on: penetration recovery without velocity
  for (int k = 0; k < static_cast<int>(c.bodies.size()); ++k) {
    EXPECT_EQ(world.body(k).getContactProcessingThreshold(), 0.0);
    EXPECT_EQ(world.body(k).getActivationState(), DISABLE_DEACTIVATION);
    EXPECT_EQ(world.body(k).getUserIndex(), k);
  }
  EXPECT_DOUBLE_EQ(world.body(0).getInvMass(), 1.0);
  // I = 2/5 m r^2 = 0.4 * 1 * 0.25 = 0.1
  EXPECT_DOUBLE_EQ(world.body(0).getLocalInertia().x(), 0.1);
}

TEST(BulletConfiguration, PairCoefficientsAreTheMinimumNotBulletsProduct) {
  Case c = scenario_case("4_oblique_impact.toml", "phi=70.0");
  Material plate_material = c.materials.at("bead");
  plate_material.name = "wall";
  plate_material.friction = 0.8;
  plate_material.restitution = 0.6;
  c.materials["wall"] = plate_material;
  c.bodies[1].material = "wall";
  // physics.md sec. 1: min(0.3, 0.8) = 0.3; min(1.0, 0.6) = 0.6.
  const PairCoefficients p = pair_coefficients(c, 0, 1);
  EXPECT_EQ(p.friction, 0.3);
  EXPECT_EQ(p.restitution, 0.6);
  EXPECT_EQ(p.rolling_length, 0.0);
  CaseWorld world(c);
  const btManifoldPoint* point = first_contact(world, 2000);
  ASSERT_NE(point, nullptr);
  EXPECT_EQ(point->m_combinedFriction, 0.3);
  EXPECT_EQ(point->m_combinedRestitution, 0.6);
  // Bullet's own rules, which the callbacks replace: products, and rolling r_a mu_b + r_b mu_a.
  btRigidBody a(1.0, nullptr, nullptr), b(1.0, nullptr, nullptr);
  a.setFriction(0.3);
  b.setFriction(0.8);
  a.setRollingFriction(0.1);
  b.setRollingFriction(0.0);
  EXPECT_DOUBLE_EQ(btManifoldResult::calculateCombinedFriction(&a, &b), 0.24);
  EXPECT_DOUBLE_EQ(btManifoldResult::calculateCombinedRollingFriction(&a, &b), 0.08);
}

TEST(BulletConfiguration, RollingAndSpinningAreLengths) {
  const Case rolling = scenario_case("6_rolling.toml", "v0=1");
  // mu_r r = 0.2 * 0.5 = 0.1 m
  EXPECT_DOUBLE_EQ(pair_coefficients(rolling, 0, 1).rolling_length, 0.1);
  const Case spinning = scenario_case("7_spinning.toml", "w0=1");
  const PairCoefficients p = pair_coefficients(spinning, 0, 1);
  // Hertz static overlap d = (m g / k_n)^(2/3), k_n = 4/3 E* sqrt(R) = 259013.47; r_c = sqrt(2 r d - d^2).
  const double d = std::pow(g / 259013.4729621053, 2.0 / 3.0);
  EXPECT_NEAR(p.spinning_length, 0.2 * std::sqrt(d - d * d), 1e-12);
  // Bullet solves spinning only beside a rolling row: a negligible rolling length enables it.
  EXPECT_EQ(p.rolling_length, kSpinEnablingRollingLength);
}

TEST(BulletReference, CohesionIsUnavailable) {
  const Case c = scenario_case("2_cohesion.toml", "g=8.0");
  const RunOutput out = run_case(c);
  EXPECT_EQ(out.status, "unavailable");
  EXPECT_NE(out.log.find("cohesion"), std::string::npos);
}

TEST(BulletReference, HeadOnImpactReturnsTheInputRestitution) {
  const Case c = scenario_case("3_normal_impact.toml", "e=0.500");
  // A rigid impulse sets the separation speed to e times the approach speed in one solve: only
  // round-off remains (measured: 2e-16 over the whole 105-value sweep).
  EXPECT_NEAR(observe(c).values.at("e_out"), 0.5, 1e-12);
}

TEST(BulletReference, DefaultThresholdsBreakThePlaneRebound) {
  // Sphere onto plate head-on at 1 m/s, e = 0.5: ours must rebound at 0.5 m/s.
  Case c = scenario_case("4_oblique_impact.toml", "phi=2.0");
  c.materials.at("bead").restitution = 0.5;
  c.bodies[0].velocity = Vec3(0, 0, -1.0);
  const double rebound = observe(c).values.at("e_n");
  EXPECT_NEAR(rebound, 0.5, 1e-12);  // rigid impulse: round-off only
  // Each of Bullet's defaults breaks the rebound (physics.md sec. 10; measured here, with the other setting
  // kept ours): the split-impulse threshold -0.04 m mixes Baumgarte position correction into every
  // contact shallower than 4 cm (0.7 m/s instead of 0.5); the default processing threshold solves
  // points before they touch.
  auto rebound_with = [&](double split_threshold, bool default_processing) {
    CaseWorld world(c);
    world.world().getSolverInfo().m_splitImpulsePenetrationThreshold = split_threshold;
    if (default_processing)
      for (int k = 0; k < 2; ++k) world.body(k).setContactProcessingThreshold(BT_LARGE_FLOAT);
    for (int n = 0; n < 2000; ++n) world.step();
    return world.body(0).getLinearVelocity().z();
  };
  EXPECT_NEAR(rebound_with(0.0, false), 0.5, 1e-12);
  EXPECT_GT(std::abs(rebound_with(-0.04, false) - 0.5), 0.1);
  EXPECT_GT(std::abs(rebound_with(0.0, true) - 0.5), 0.1);
  std::printf("rebound at e = 0.5: default split threshold %.6f, default processing threshold %.6f\n",
              rebound_with(-0.04, false), rebound_with(0.0, true));
}

TEST(BulletReference, ObliqueImpactAt70DegreesSpinsAt3RadPerSecond) {
  const Case c = scenario_case("4_oblique_impact.toml", "phi=70.0");
  const Observables o = observe(c);
  // Above phi_th = 64.54 deg the rigid contact slides throughout: w' = 5/2 mu (1+e) v_n / r = 3 and
  // e_t = 1 - mu (1+e)/tan(phi) exactly; one impulse solve leaves round-off (1e-12 relative).
  EXPECT_NEAR(o.values.at("omega_out"), 3.0, 3e-12);
  EXPECT_NEAR(o.values.at("e_t"), 1.0 - 0.6 / std::tan(70.0 * std::numbers::pi / 180.0), 1e-12);
  EXPECT_EQ(o.values.at("slid_throughout"), 1.0);
}

TEST(BulletReference, SlidingBoxAndFrozenSphereDistance) {
  const double closed_form = 5.0 * 5.0 / (2.0 * 0.5 * g);  // 2.5484 m
  Case box = scenario_case("5_sliding.toml", "box v0=5");
  box.settle_time = 0.05;  // a rigid box is at rest on the plate within a few steps
  box.duration = 1.1;      // stop at v0/(mu g) = 1.019 s
  // Measured 2.4e-3 m short: the box's four contact points share the Coulomb budget through
  // warm-started (stale) friction impulses and decelerate slightly faster than mu g. 3e-3 m bounds it.
  EXPECT_NEAR(observe(box).values.at("distance"), closed_form, 3e-3);

  // A sphere with rotation frozen (angular factor 0) has one contact point: measured 1e-5 of the
  // closed form (the stop is detected at 1e-3 m/s, 1e-7 m before it), 1e-4 m bounds it.
  Case sphere = box;
  sphere.bodies[0].shape = Shape::sphere;
  sphere.bodies[0].radius = 0.5;
  CaseWorld world(sphere);
  world.body(0).setAngularFactor(0.0);
  const long settle = std::lround(sphere.settle_time / sphere.dt);
  for (long n = 0; n < settle; ++n) world.step();
  world.launch();
  const double x0 = world.body(0).getWorldTransform().getOrigin().x();
  for (long n = 0; n < std::lround(sphere.duration / sphere.dt); ++n) world.step();
  EXPECT_NEAR(world.body(0).getWorldTransform().getOrigin().x() - x0, closed_form, 1e-4);
}

TEST(BulletReference, RollingStopTime) {
  Case c = scenario_case("6_rolling.toml", "v0=1");
  c.settle_time = 0.05;
  c.duration = 0.6;
  const Observables o = observe(c);
  // Closed form 0.5097 s (physics.md sec. 7.6). The stop is detected at 1e-3 m/s, 0.7 ms early at the rolling
  // deceleration M_r/(r (m + I/r^2)) = 1.40 m/s^2; Bullet clamps the rolling impulse at exactly
  // mu_r r |lambda_n| on the one active tangent axis (rolling along x), and its resting contact
  // misses about one step in twenty and doubles the next, which averages out. 2 ms bounds both.
  EXPECT_NEAR(o.values.at("stop_time"), 0.5097, 2e-3);
  // Slip ends when v = w r: 0.1853 s (physics.md sec. 7.6); the kinematic test sees it within one frame (1e-4 s).
  EXPECT_NEAR(o.values.at("pure_rolling_time"), 0.1853, 2e-4);
}

TEST(BulletReference, SpinningStopTime) {
  Case c = scenario_case("7_spinning.toml", "w0=1");
  c.settle_time = 0.05;
  c.duration = 1.6;
  const double d = std::pow(g / 259013.4729621053, 2.0 / 3.0);  // Hertz static overlap, as above
  const double torque = 0.2 * std::sqrt(d - d * d) * g;           // mu_t r_c m g
  const double stop = 0.1 * 1.0 / torque;                         // I w0 / torque
  // The spin stops against a constant torque; detection at 1e-3 rad/s is 1e-3 * I / torque = 1.5 ms
  // early; plus the resting contact's missed steps: 1% of the stop time bounds it.
  EXPECT_NEAR(observe(c).values.at("spin_stop_time"), stop, 1e-2 * stop);
}

TEST(BulletReference, GroupRunnerSplitsWallTimeAndKeepsALog) {
  const Case c = scenario_case("3_normal_impact.toml", "e=0.500");
  const Case cohesive = scenario_case("2_cohesion.toml", "g=8.0");
  const std::string dir = testing::TempDir() + "/bullet_group";
  const std::vector<RunOutput> out = reference_code().run_group({c, cohesive}, {dir, 60.0});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].status, "ok");
  EXPECT_EQ(out[1].status, "unavailable");
  EXPECT_EQ(out[0].wall_seconds, out[1].wall_seconds);
  EXPECT_EQ(reference_code().name, "bullet");
  EXPECT_NE(reference_code().version().find("3.24"), std::string::npos);
  std::ifstream log(dir + "/bullet.log");
  EXPECT_TRUE(log.good());
}

}  // namespace
}  // namespace demcheck::bullet
