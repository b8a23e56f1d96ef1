// The two contact rules a scenario chooses: the load of the Coulomb limit where the bodies cohere
// (physics.md eqs. (33), (33a)) and Flores' v_o (eq. (22)).
#include <gtest/gtest.h>

#include "demcheck/solver/contact.h"
#include "support/glass_beads.h"

using namespace demcheck;
using namespace demcheck::solver;

namespace {

constexpr double kCohesion = 5.0;   // N, constant law
constexpr double kFriction = 0.5;

Material cohesive() {
  Material m = test::glass(1.0);
  m.friction = kFriction;
  m.cohesion.model = CohesionModel::constant;
  m.cohesion.constant_force = kCohesion;
  return m;
}

// Two spheres of radius 5 mm, 0.5 mm into each other along z (Hooke: about 12 N), the stored tangential
// displacement far beyond the Coulomb limit (1 mm along x): the contact slides and |F_t| is the limit.
ContactForces sliding_contact(const Settings& settings) {
  const Body i = test::bead(Vec3::Zero(), 5e-3, cohesive());
  const Body j = test::bead(Vec3(0.0, 0.0, 10e-3 - 0.5e-3), 5e-3, cohesive());
  const PairLaw law = make_pair_law(i, j, settings);
  const ContactGeometry g = sphere_sphere(BodyKinematics{i.position}, i.radius, BodyKinematics{j.position}, j.radius);
  ContactState state{Vec3(1e-3, 0.0, 0.0), 1.0};
  return contact_forces(law, g, state, settings);
}

Settings hooke() {
  Settings s;
  s.model = NormalModel::hooke;
  return s;
}

}  // namespace

TEST(CoulombLoad, TheRepulsiveForceCarriesTheLimitByDefault) {
  const ContactForces f = sliding_contact(hooke());
  ASSERT_GT(f.normal_force, kCohesion);  // pressed harder than the cohesion pulls
  EXPECT_EQ(f.cohesion, kCohesion);
  EXPECT_TRUE(f.tangential.sliding);
  // |F_t| = mu F_n (eq. (33)): the cohesion adds mu F_c to what the net load would allow.
  EXPECT_NEAR(f.tangential.force.norm(), kFriction * f.normal_force, 1e-12 * f.normal_force);
}

TEST(CoulombLoad, TheNetRuleTakesTheCohesionOff) {
  Settings s = hooke();
  s.coulomb_load = CoulombLoad::net;
  const ContactForces f = sliding_contact(s);
  EXPECT_TRUE(f.tangential.sliding);
  // |F_t| = mu |F_n - F_c| (eq. (33a)).
  EXPECT_NEAR(f.tangential.force.norm(), kFriction * (f.normal_force - kCohesion), 1e-12 * f.normal_force);
}

namespace {

// A contact whose first step approaches at `approach` m/s along its normal.
double impact_speed_of(double approach, const Settings& settings) {
  ContactGeometry g;
  g.normal_speed = -approach;
  return new_contact_state(g, settings).impact_speed;
}

}  // namespace

TEST(FloresImpactSpeed, AnImpactKeepsItsOwnSpeedEvenBelowTheCharacteristicVelocity) {
  Settings s;
  s.characteristic_velocity = 1.0;
  s.flores_rest_speed = 0.01;
  EXPECT_EQ(impact_speed_of(0.3, s), 0.3);   // eq. (22): v_o = -v_n at the first step
  EXPECT_EQ(impact_speed_of(2.0, s), 2.0);
  EXPECT_EQ(impact_speed_of(0.02, s), 0.02);
}

TEST(FloresImpactSpeed, AContactThatBeginsAtRestTakesTheCharacteristicVelocity) {
  Settings s;
  s.characteristic_velocity = 1.5;
  s.flores_rest_speed = 0.01;
  EXPECT_EQ(impact_speed_of(0.005, s), 1.5);
  EXPECT_EQ(impact_speed_of(0.0, s), 1.5);
  EXPECT_EQ(impact_speed_of(-0.2, s), 1.5);  // separating at its first step
}

TEST(FloresImpactSpeed, ChronosRuleFloorsEveryContactAtTheCharacteristicVelocity) {
  Settings s;
  s.characteristic_velocity = 1.0;
  s.flores_impact_speed = FloresImpactSpeed::floored_at_vc;
  EXPECT_EQ(impact_speed_of(0.3, s), 1.0);
  EXPECT_EQ(impact_speed_of(2.0, s), 2.0);
}
