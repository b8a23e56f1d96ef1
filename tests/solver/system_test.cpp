// The System: motions (free, fixed, prescribed), delayed gravity, per-corner box contacts, and the
// integrator's arithmetic on a single step.
#include <gtest/gtest.h>

#include <set>

#include "demcheck/solver/system.h"

namespace demcheck::solver {
namespace {

Material bead() {
  Material m;
  m.young = 0.5e6;
  m.poisson = 0.3;
  m.restitution = 0.5;
  m.friction = 0.5;
  return m;
}

Body sphere(const std::string& name, const Vec3& position) {
  Body b;
  b.name = name;
  b.material = bead();
  b.radius = 0.5;
  b.mass = 1.0;
  b.position = position;
  return b;
}

Body plate() {
  Body b;
  b.name = "plate";
  b.shape = Shape::plate;
  b.motion = Motion::fixed;
  b.material = bead();
  return b;
}

TEST(System, SemiImplicitEulerStep) {
  // Free fall, g = -10: v1 = 0 + dt g = -1e-4 (dt = 1e-5), then x1 = x0 + dt v1 = 2 - 1e-9.
  Settings s;
  s.gravity = Vec3(0, 0, -10);
  System system({sphere("a", Vec3(0, 0, 2))}, s);
  system.step();
  EXPECT_DOUBLE_EQ(system.bodies()[0].velocity.z(), -1e-4);
  EXPECT_DOUBLE_EQ(system.bodies()[0].position.z(), 2.0 - 1e-9);
  EXPECT_DOUBLE_EQ(system.time(), 1e-5);
}

TEST(System, GravityStartsAtItsTime) {
  Settings s;
  s.gravity = Vec3(0, 0, -10);
  s.gravity_start = 5e-5;
  System system({sphere("a", Vec3(0, 0, 2))}, s);
  for (int k = 0; k < 5; ++k) system.step();
  EXPECT_EQ(system.bodies()[0].velocity.z(), 0.0);  // t = 0 .. 4e-5: no gravity yet
  system.step();
  EXPECT_LT(system.bodies()[0].velocity.z(), 0.0);
}

TEST(System, FixedAndPrescribedBodiesIgnoreForces) {
  Settings s;
  Body fixed = sphere("fixed", Vec3(0, 0, 0));
  fixed.motion = Motion::fixed;
  Body pushed = sphere("pushed", Vec3(0, 0, 0.999));  // 1 mm overlap with `fixed`
  pushed.motion = Motion::prescribed;
  pushed.velocity = Vec3(0, 0, -0.1);
  System system({fixed, pushed}, s);
  for (int k = 0; k < 10; ++k) system.step();
  EXPECT_EQ(system.bodies()[0].position, Vec3::Zero());
  EXPECT_DOUBLE_EQ(system.bodies()[1].velocity.z(), -0.1);
  EXPECT_NEAR(system.bodies()[1].position.z(), 0.999 - 10 * 1e-5 * 0.1, 1e-15);
  ASSERT_EQ(system.contacts().size(), 1u);
  EXPECT_GT(system.contacts()[0].normal_force.z(), 0.0);  // on j (pushed), repulsive: +z
}

TEST(System, FixedBodyCountsAsInfiniteMass) {
  Settings s;
  Body fixed = sphere("fixed", Vec3(0, 0, 0));
  fixed.motion = Motion::fixed;
  System system({fixed, sphere("free", Vec3(0, 0, 1.0))}, s);
  EXPECT_DOUBLE_EQ(system.pair_law(0, 1).properties.mass_eff, 1.0);
  EXPECT_DOUBLE_EQ(system.pair_law(0, 1).properties.radius_eff, 0.25);
}

TEST(System, BoxCornersAreSeparateContactPoints) {
  // A 1 m cube sunk 1 mm into the plate: its four bottom corners touch, each its own contact point.
  Body box;
  box.name = "box";
  box.shape = Shape::box;
  box.material = bead();
  box.mass = 1.0;
  box.half_extents = Vec3(0.5, 0.5, 0.5);
  box.position = Vec3(0, 0, 0.499);
  box.velocity = Vec3(1, 0, 0);
  Settings s;
  s.model = NormalModel::hertz;
  System system({box, plate()}, s);
  system.step();
  std::set<int> points;
  for (const ContactRecord& c : system.contacts()) {
    points.insert(c.key.point);
    EXPECT_NEAR(c.overlap, 1e-3, 1e-12);
    EXPECT_EQ(c.key.body_i, 0);  // the box is i, the plate always j
    EXPECT_EQ(c.key.body_j, 1);
  }
  EXPECT_EQ(points, (std::set<int>{0, 1, 2, 3}));
  // Sliding at 1 m/s: the friction on the box opposes the motion at every corner.
  for (const ContactRecord& c : system.contacts()) EXPECT_GT(c.tangential_force.x(), 0.0);  // on the plate
  EXPECT_LT(system.bodies()[0].velocity.x(), 1.0);
}

TEST(System, HistorySurvivesWhileTheContactLasts) {
  // A sphere pressed 1 mm into the plate and sliding slowly sticks: the spring grows every step.
  Body ball = sphere("ball", Vec3(0, 0, 0.499));
  ball.motion = Motion::prescribed;
  ball.velocity = Vec3(1e-3, 0, 0);
  ball.material.restitution = 1.0;  // no dashpot: the force is the spring alone
  Body wall = plate();
  wall.material.restitution = 1.0;
  Settings s;
  System system({ball, wall}, s);
  system.step();
  const double first = system.contacts()[0].tangential_force.norm();
  system.step();
  EXPECT_NEAR(system.contacts()[0].tangential_force.norm(), 2.0 * first, 1e-9 * first);
}

TEST(System, BoxAgainstSphereIsRejected) {
  Body box;
  box.name = "box";
  box.shape = Shape::box;
  box.material = bead();
  box.mass = 1.0;
  box.half_extents = Vec3(0.5, 0.5, 0.5);
  EXPECT_THROW(System({box, sphere("a", Vec3(3, 0, 0))}, Settings{}), std::invalid_argument);
}

}  // namespace
}  // namespace demcheck::solver
