// The tangential history (projection, Coulomb clip) and the no-reversal guard of the rolling and
// spinning torques, on hand-built geometries.
#include <gtest/gtest.h>

#include <cmath>

#include "demcheck/solver/rolling.h"
#include "demcheck/solver/spinning.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {
namespace {

ContactGeometry sliding_contact(const Vec3& tangential_velocity, double overlap) {
  ContactGeometry g;
  g.normal = -Vec3::UnitZ();
  g.overlap = overlap;
  g.tangential_velocity = tangential_velocity;
  g.relative_velocity = tangential_velocity;
  return g;
}

TEST(Tangential, ProjectionKeepsLengthAndLeavesThePlane) {
  // delta_t = (3, 0, 4) against n = z: projected (3, 0, 0), rescaled to length 5 -> (5, 0, 0).
  const Vec3 carried = project_onto_tangent_plane(Vec3(3, 0, 4), Vec3::UnitZ());
  EXPECT_NEAR(carried.x(), 5.0, 1e-15);
  EXPECT_NEAR(carried.z(), 0.0, 1e-15);
  EXPECT_EQ(project_onto_tangent_plane(Vec3(0, 0, 2), Vec3::UnitZ()), Vec3::Zero());
}

TEST(Tangential, StickBelowTheCoulombLimit) {
  // Hooke-like: k_t = 1000 N/m, g_t = 0. Stored (0.001, 0, 0), v_t = (0.1, 0, 0), dt = 0.01:
  // delta_t = 0.001 + 0.001 = 0.002 m; F' = -1000 * 0.002 = -2 N; limit 5 N -> stick.
  const TangentialParameters p{1000.0, 0.0, 0.0, 0.0};
  const TangentialForce t = tangential_force(p, sliding_contact(Vec3(0.1, 0, 0), 1e-3), Vec3(0.001, 0, 0), 5.0,
                                             0.01, TangentialMode::multistep);
  EXPECT_FALSE(t.sliding);
  EXPECT_NEAR(t.force.x(), -2.0, 1e-12);
  EXPECT_NEAR(t.displacement.x(), 0.002, 1e-15);
}

TEST(Tangential, CoulombClipRescalesTheSpring) {
  // k_t = 1000, g_t = 10 N s/m, delta_t = 0.01 + 0.001 = 0.011, v_t = 0.1:
  // F' = -1000 * 0.011 - 10 * 0.1 = -12 N > limit 3 N -> F = -3 N;
  // default reset (the paper): the spring alone gives F: delta_t = 3 / 1000 = 0.003 m.
  const TangentialParameters p{1000.0, 10.0, 0.0, 0.0};
  const TangentialForce t = tangential_force(p, sliding_contact(Vec3(0.1, 0, 0), 1e-3), Vec3(0.01, 0, 0), 3.0,
                                             0.01, TangentialMode::multistep);
  EXPECT_TRUE(t.sliding);
  EXPECT_NEAR(t.force.x(), -3.0, 1e-12);
  EXPECT_NEAR(t.displacement.x(), 0.003, 1e-15);
  // Next step at the same slip speed: F' = -1000 (0.003 + 0.001) - 1 = -5 N, still beyond the limit.
  const TangentialForce next = tangential_force(p, sliding_contact(Vec3(0.1, 0, 0), 1e-3), t.displacement, 3.0,
                                                0.01, TangentialMode::multistep);
  EXPECT_TRUE(next.sliding);
}

TEST(Tangential, CoulombClipResetsSpringAndDashpot) {
  // As above with the LAMMPS rule: delta_t = -(F + g_t v_t) / k_t = -(-3 + 1) / 1000 = 0.002 m.
  const TangentialParameters p{1000.0, 10.0, 0.0, 0.0};
  const TangentialForce t = tangential_force(p, sliding_contact(Vec3(0.1, 0, 0), 1e-3), Vec3(0.01, 0, 0), 3.0,
                                             0.01, TangentialMode::multistep, CoulombReset::spring_and_dashpot);
  EXPECT_TRUE(t.sliding);
  EXPECT_NEAR(t.force.norm(), 3.0, 1e-12);
  EXPECT_NEAR(t.force.x(), -3.0, 1e-12);
  EXPECT_NEAR(t.displacement.x(), 0.002, 1e-15);
  // The reset spring plus dashpot alone give the clipped force again.
  EXPECT_NEAR(-1000.0 * t.displacement.x() - 10.0 * 0.1, -3.0, 1e-12);
}

TEST(Tangential, MindlinExponentScalesWithOverlap) {
  // s = 1/2: the spring is k_t delta_n^(1/2) = 1000 * sqrt(0.04) = 200 N/m; delta_t = 0.001 -> -0.2 N.
  const TangentialParameters p{1000.0, 0.0, 0.5, 0.25};
  const TangentialForce t = tangential_force(p, sliding_contact(Vec3(0.1, 0, 0), 0.04), Vec3::Zero(), 10.0, 0.01,
                                             TangentialMode::multistep);
  EXPECT_NEAR(t.force.x(), -0.2, 1e-12);
}

TEST(Tangential, OneStepForgetsTheHistory) {
  // onestep: delta_t = v_t dt = 0.001 whatever was stored.
  const TangentialParameters p{1000.0, 0.0, 0.0, 0.0};
  const TangentialForce t = tangential_force(p, sliding_contact(Vec3(0.1, 0, 0), 1e-3), Vec3(0.5, 0, 0), 100.0,
                                             0.01, TangentialMode::onestep);
  EXPECT_NEAR(t.force.x(), -1.0, 1e-12);
}

TEST(RollingGuard, FullTorqueWhenFarFromRest) {
  // Sphere r = 0.5, I = 0.1, rolling at w_y = 2 rad/s on a plate (n = -z):
  // v_rot = r (w x n) = 0.5 * (0,2,0) x (0,0,-1) = (-1, 0, 0); |M_r| = mu_r r |F_n| = 0.2 * 0.5 * 9.81.
  ContactGeometry g = sliding_contact(Vec3::Zero(), 1e-3);
  g.radius_i = 0.5;
  g.j_is_plate = true;
  const TorquePair t = rolling_torque(g, Vec3(0, 2, 0), Vec3::Zero(), 0.2, 9.81, {10.0, 0.0}, 1e-5);
  EXPECT_NEAR(t.on_i.norm(), 0.981, 1e-12);
  EXPECT_LT(t.on_i.y(), 0.0);  // opposes w_y > 0
  EXPECT_EQ(t.on_j, Vec3::Zero());
}

TEST(RollingGuard, NeverReversesWithinAStep) {
  // w_y = 1e-3 rad/s: |v_rot| = 5e-4 m/s. The full torque 0.981 N m would change w by
  // dt * 0.981 / 0.1 = 9.81e-2 rad/s over dt = 1e-3, reversing it. The guard limits lambda to
  // |v_rot| / (dt r^2 / I) = 5e-4 / (1e-3 * 0.25 * 10) = 0.2 N, so w_y reaches exactly 0.
  ContactGeometry g = sliding_contact(Vec3::Zero(), 1e-3);
  g.radius_i = 0.5;
  g.j_is_plate = true;
  const double dt = 1e-3, inverse_inertia = 10.0;
  const Vec3 w(0, 1e-3, 0);
  const TorquePair t = rolling_torque(g, w, Vec3::Zero(), 0.2, 9.81, {inverse_inertia, 0.0}, dt);
  const Vec3 after = w + dt * inverse_inertia * t.on_i;
  EXPECT_NEAR(t.on_i.norm(), 0.2 * 0.5, 1e-15);
  EXPECT_NEAR(after.y(), 0.0, 1e-18);
}

TEST(SpinningGuard, TorqueAndNoReversal) {
  // Spinning at w_z = 1 on a plate (n = -z), r_c = sqrt(2 * 0.5 * 1e-3 - 1e-6) = 0.0316070,
  // |M_t| = 0.2 * 0.0316070 * 9.81 = 0.0620129 N m, slowing the spin.
  ContactGeometry g = sliding_contact(Vec3::Zero(), 1e-3);
  g.radius_i = 0.5;
  g.j_is_plate = true;
  const TorquePair full = spinning_torque(g, Vec3(0, 0, 1), Vec3::Zero(), 0.2, 9.81, {10.0, 0.0}, 1e-5);
  EXPECT_NEAR(full.on_i.norm(), 0.2 * 0.0316069613 * 9.81, 1e-9);
  EXPECT_LT(full.on_i.z(), 0.0);
  // w_z = 1e-2 with dt = 1e-1: the full torque would reverse it (0.062 * 10 * 0.1 = 0.062 > 0.01);
  // the guard brings it exactly to rest.
  const Vec3 w(0, 0, 1e-2);
  const TorquePair t = spinning_torque(g, w, Vec3::Zero(), 0.2, 9.81, {10.0, 0.0}, 0.1);
  EXPECT_NEAR((w + 0.1 * 10.0 * t.on_i).z(), 0.0, 1e-18);
  // At rest (after every other load) there is nothing to resist.
  EXPECT_EQ(spinning_torque(g, Vec3::Zero(), Vec3::Zero(), 0.2, 9.81, {10.0, 0.0}, 1e-5).on_i, Vec3::Zero());
}

}  // namespace
}  // namespace demcheck::solver
