// What each reference adapter reports it gave its code (given.h), for one case each, against numbers
// computed by hand (tests/support/hand_computed.h: the two-body tests' material, E = 0.5 MPa,
// nu = 0.3, spheres r = 0.5 m, m = 1 kg); and the restitution a normal law implies
// (parameterisation), which must return the e that built the dashpot.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/bodies.h"
#include "../support/hand_computed.h"
#include "demcheck/bullet/bullet.h"
#include "demcheck/lammps/lammps.h"
#include "demcheck/parameterisation/parameterisation.h"
#include "demcheck/yade/yade.h"

namespace demcheck {
namespace {

using namespace demcheck::hand_computed;

// sqrt(0.5): the square root of R = r = 0.5 m of a sphere on a plate.
constexpr double kRootRadiusPlate = 0.70710678118654752;

void expect_hand(double actual, double expected) {
  EXPECT_NEAR(actual, expected, kRelativeTolerance * std::abs(expected)) << "hand-computed " << expected;
}

Material bead(double restitution, double rolling = 0.0) {
  Material m;
  m.name = "bead";
  m.young = kYoung;
  m.poisson = kPoisson;
  m.restitution = restitution;
  m.friction = 0.5;
  m.rolling_friction = rolling;
  return m;
}

BodySpec sphere(const std::string& name, double z, double vz) {
  return test::paper_sphere(name, "bead", Vec3(0, 0, z), Vec3(0, 0, vz));
}

BodySpec plate() { return test::fixed_plate("bead"); }

// Two spheres head-on (test 3's pair), or one sphere dropped on a plate under gravity.
Case pair_case(NormalModel model, double restitution) {
  Case c;
  c.test = "normal_impact";
  c.label = "e=0.500";
  c.model = model;
  c.materials["bead"] = bead(restitution);
  c.bodies = {sphere("a", 0.0, 1.0), sphere("b", 1.1, -1.0)};
  return c;
}

Case plate_case(NormalModel model, double restitution, double rolling = 0.0) {
  Case c;
  c.test = "rolling";
  c.label = "v0=1";
  c.model = model;
  c.gravity = Vec3(0, 0, -9.81);
  c.materials["bead"] = bead(restitution, rolling);
  c.bodies = {sphere("ball", 0.5, 0.0), plate()};
  return c;
}

const GivenParameter& get(const std::vector<GivenParameter>& given, const std::string& contact, const std::string& name) {
  for (const GivenParameter& p : given)
    if (p.contact == contact && p.name == name) return p;
  static const GivenParameter none{};
  ADD_FAILURE() << "no " << name << " for " << contact;
  return none;
}

TEST(ContactTypes, OnePerKindOfPairNamedByTheFirstTwoBodies) {
  Case c = plate_case(NormalModel::hooke, 0.5);
  c.bodies = {plate(), sphere("s1", 0.5, 0.0), sphere("s2", 1.5, 0.0), sphere("s3", 2.5, 0.0)};
  const std::vector<ContactType> types = contact_types(c);
  ASSERT_EQ(types.size(), 2u);
  EXPECT_EQ(types[0].name, "s1-plate");
  EXPECT_EQ(types[1].name, "s1-s2");
  c.bodies[3].radius = 0.25;  // another kind of sphere: its own contact types
  EXPECT_EQ(contact_types(c).size(), 4u);
}

TEST(ImpliedRestitution, ReturnsTheRestitutionThatBuiltTheDashpot) {
  // physics.md eq. (16) inverts eq. (15); the Hertz inversion inverts eqs. (18)-(19).
  expect_hand(parameterisation::hooke_restitution(kMass, kHookeStiffness, kHookeDamping), kRestitution);
  EXPECT_NEAR(parameterisation::hertz_restitution(kMass, kHertzStiffnessPair, kHertzDamping), kRestitution, 1e-12);
  EXPECT_EQ(parameterisation::hooke_restitution(kMass, kHookeStiffness, 0.0), 1.0);
  EXPECT_EQ(parameterisation::hooke_restitution(kMass, kHookeStiffness, std::sqrt(4.0 * kMass * kHookeStiffness)), 0.0);
  // Flores: 8/5 K (1 - e)/e at e = 0.5 is 8/5 K.
  EXPECT_NEAR(parameterisation::flores_restitution(kHertzStiffnessPair, 1.6 * kHertzStiffnessPair), 0.5, 1e-15);
}

TEST(LammpsGiven, HookePairIsPhysicsEquations14And15) {
  const std::vector<GivenParameter> given = lammps::given_parameters(pair_case(NormalModel::hooke, 0.5),
                                                                     lammps::Mapping::workaround);
  EXPECT_EQ(get(given, "a-b", "k_n").code_keyword, "pair_coeff hooke k_n");
  expect_hand(get(given, "a-b", "k_n").value, kHookeStiffness);
  expect_hand(get(given, "a-b", "k_n").normalised, kHookeStiffness);
  expect_hand(get(given, "a-b", "g_n").normalised, kHookeDamping);
  expect_hand(get(given, "a-b", "e_n").normalised, 0.5);
  expect_hand(get(given, "a-b", "k_t").normalised, kHookeStiffness);  // eq. (28): k_t = k_n
  EXPECT_EQ(get(given, "a-b", "g_t").value, 1.0);                      // x_gamma,t = 1
  expect_hand(get(given, "a-b", "g_t").normalised, kHookeDamping);     // g_t = g_n
  EXPECT_EQ(get(given, "a-b", "mu_s").normalised, 0.5);
}

TEST(LammpsGiven, HertzWallOfTheWorkaroundIsTheSolversAndTheNaiveOneIsStiffer) {
  const Case c = plate_case(NormalModel::hertz, 0.5);
  const std::vector<GivenParameter> workaround = lammps::given_parameters(c, lammps::Mapping::workaround);
  expect_hand(get(workaround, "ball-plate", "k_n").normalised, kHertzStiffnessPlate);
  // kt = 8 G* on the wall, times sqrt(R): 8 * 56561.08597285068 * sqrt(0.5)
  expect_hand(get(workaround, "ball-plate", "k_t").normalised, 8.0 * kEffectiveShear * kRootRadiusPlate);
  // The Tsuji argument is a bisection to the last bit; the fit is a degree-6 polynomial.
  EXPECT_NEAR(get(workaround, "ball-plate", "e_n").normalised, 0.5, 1e-12);

  const std::vector<GivenParameter> naive = lammps::given_parameters(c, lammps::Mapping::naive);
  EXPECT_EQ(get(naive, "ball-plate", "k_n").code_keyword, "wall/gran hertz/material E");
  EXPECT_EQ(get(naive, "ball-plate", "k_n").value, kYoung);
  // wall/gran hertz/material: 4/3 E / (2 (1 - nu)) sqrt(R) = 4/3 * 0.5e6 / 1.4 * sqrt(0.5) = 336717.5148507369,
  // (1 - nu^2)/(1 - nu) = 1 + nu = 1.3 times the solver's 259013.4729621053.
  expect_hand(get(naive, "ball-plate", "k_n").normalised, 336717.5148507369);
  expect_hand(get(naive, "ball-plate", "k_n").normalised, (1.0 + kPoisson) * kHertzStiffnessPlate);
  // wall/gran mindlin NULL: E/4 (2 - nu)(1 + nu) sqrt(R) = 125000 * 2.21 * sqrt(0.5) = 195338.2483027838
  expect_hand(get(naive, "ball-plate", "k_t").normalised, 195338.2483027838);
  // damping tsuji with e itself: alpha(0.5) = 1.2728 - 4.2783/2 + 11.087/4 - 22.348/8 + 27.467/16 - 18.022/32
  // + 4.8218/64 = 0.340740625 instead of the 0.4817692577645866 of physics.md eq. (97); its beta =
  // alpha / sqrt(5) = 0.1523837, and exp(-pi beta / sqrt(1 - beta^2)) = 0.6160760311847482.
  EXPECT_NEAR(get(naive, "ball-plate", "e_n").normalised, 0.6160760311847482, 1e-12);
}

TEST(YadeGiven, MindlinWallAndViscElPair) {
  const std::vector<GivenParameter> mindlin = yade::given_parameters(plate_case(NormalModel::hertz, 0.5));
  expect_hand(get(mindlin, "ball-plate", "k_n").normalised, kHertzStiffnessPlate);
  // 2 sqrt(4 R) G / (2 - nu), G = E / (2 (1 + nu)): 2 * 2 sqrt(0.5) * 192307.6923 / 1.7 = 8 G* sqrt(R)
  expect_hand(get(mindlin, "ball-plate", "k_t").normalised, 8.0 * kEffectiveShear * kRootRadiusPlate);
  EXPECT_NEAR(get(mindlin, "ball-plate", "e_n").normalised, 0.5, 1e-12);
  // YADE's cn = h(en) sqrt(2 E* sqrt(R) M) delta^(1/4) is eq. (19): h(0.5) sqrt(3/2 M K) with M = 1 kg
  const double g_n = kHertzDampingFactor * std::sqrt(1.5 * kHertzStiffnessPlate);
  expect_hand(get(mindlin, "ball-plate", "g_n").normalised, g_n);
  // cs = cn, where eq. (30) has h(e) sqrt(M k_t)
  expect_hand(get(mindlin, "ball-plate", "g_t").normalised, g_n);

  const std::vector<GivenParameter> viscel = yade::given_parameters(pair_case(NormalModel::hooke, 0.5));
  EXPECT_EQ(get(viscel, "a-b", "k_n").code_keyword, "ViscElMat kn (of a)");
  expect_hand(get(viscel, "a-b", "k_n").value, 2.0 * kHookeStiffness);  // each sphere carries 2 K
  expect_hand(get(viscel, "a-b", "k_n").normalised, kHookeStiffness);  // in series: K
  expect_hand(get(viscel, "a-b", "g_n").normalised, kHookeDamping);
  expect_hand(get(viscel, "a-b", "e_n").normalised, 0.5);
}

TEST(BulletGiven, RestitutionFrictionAndTheRollingLength) {
  const std::vector<GivenParameter> given = bullet::given_parameters(plate_case(NormalModel::hooke, 0.5, 0.1));
  EXPECT_EQ(get(given, "ball-plate", "e_n").normalised, 0.5);
  EXPECT_EQ(get(given, "ball-plate", "mu_s").normalised, 0.5);
  // the rolling length mu_r r = 0.1 * 0.5 m over the lever r = 0.5 m
  EXPECT_EQ(get(given, "ball-plate", "mu_r").value, 0.05);
  EXPECT_EQ(get(given, "ball-plate", "mu_r").unit, "m");
  EXPECT_NEAR(get(given, "ball-plate", "mu_r").normalised, 0.1, 1e-16);
  for (const GivenParameter& p : given) EXPECT_NE(p.name, "k_n") << "a rigid contact has no stiffness";
}

}  // namespace
}  // namespace demcheck
