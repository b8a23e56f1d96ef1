// references/parameterisation's effective values, stiffnesses, damping and cohesion against the
// numbers computed by hand in tests/support/hand_computed.h (the arithmetic is there). The solver,
// which writes the same formulas apart, is pinned to the same numbers in
// tests/solver/hand_computed_test.cpp. (Flores' damping factor is the solver's only: the
// parameterisation has no Flores coefficient.)
#include <gtest/gtest.h>

#include <cmath>

#include "../support/hand_computed.h"
#include "demcheck/parameterisation/parameterisation.h"

namespace demcheck::parameterisation {
namespace {

using namespace demcheck::hand_computed;

void expect_hand(double actual, double expected) {
  EXPECT_NEAR(actual, expected, kRelativeTolerance * std::abs(expected)) << "hand-computed " << expected;
}

Material with_cohesion(const Cohesion& cohesion) {
  Material m;
  m.young = kYoung;
  m.poisson = kPoisson;
  m.restitution = kRestitution;
  m.cohesion = cohesion;
  return m;
}

Cohesion constant(double force) {
  Cohesion c;
  c.model = CohesionModel::constant;
  c.constant_force = force;
  return c;
}

Cohesion dmt(double coefficient) {
  Cohesion c;
  c.model = CohesionModel::dmt;
  c.dmt_coefficient = coefficient;
  return c;
}

Cohesion perko(double hamaker, double cleanliness, double separation) {
  Cohesion c;
  c.model = CohesionModel::perko;
  c.hamaker = hamaker;
  c.cleanliness = cleanliness;
  c.separation = separation;
  return c;
}

TEST(ParameterisationHandComputed, EffectiveYoungAndShear) {
  expect_hand(effective_young(kYoung, kPoisson, kYoung, kPoisson), kEffectiveYoung);
  // Mindlin's 2(2 - nu)(1 + nu), not the paper's 2(2 + nu)(1 - nu) (77639.76 Pa).
  expect_hand(effective_shear(kYoung, kPoisson, kYoung, kPoisson), kEffectiveShear);
}

TEST(ParameterisationHandComputed, NormalStiffness) {
  expect_hand(hertz_stiffness(kEffectiveYoung, kRadiusPair), kHertzStiffnessPair);
  expect_hand(hertz_stiffness(kEffectiveYoung, kRadiusPlate), kHertzStiffnessPlate);
  expect_hand(hooke_stiffness(kEffectiveYoung, kRadiusPair, kMass, kCharacteristicVelocity), kHookeStiffness);
}

TEST(ParameterisationHandComputed, NormalDamping) {
  expect_hand(hooke_damping(kMass, kHookeStiffness, kRestitution), kHookeDamping);
  expect_hand(hertz_damping_factor(kRestitution), kHertzDampingFactor);
  expect_hand(hertz_damping(kMass, kHertzStiffnessPair, kRestitution), kHertzDamping);
}

TEST(ParameterisationHandComputed, MindlinTangential) {
  expect_hand(mindlin_stiffness(kEffectiveShear, kRadiusPair), kMindlinStiffness);
  expect_hand(mindlin_damping(kMass, kMindlinStiffness, kRestitution), kMindlinDamping);
}

TEST(ParameterisationHandComputed, CohesionOfOneMaterial) {
  expect_hand(cohesion_force(dmt(kDmtCoefficient), kRadiusPair), kDmtForce);
  expect_hand(cohesion_force(perko(kHamaker, kCleanliness, kSeparation), kRadiusPair), kPerkoForce);
  EXPECT_EQ(cohesion_force(constant(kConstantForce), kRadiusPair), kConstantForce);
  EXPECT_EQ(cohesion_force(Cohesion{}, kRadiusPair), 0.0);
}

TEST(ParameterisationHandComputed, CohesionOfTwoMaterials) {
  expect_hand(pair_cohesion_force(with_cohesion(constant(kConstantForce)), with_cohesion(dmt(kDmtCoefficient)),
                                  kRadiusPair),
              kConstantAgainstDmtForce);
  EXPECT_EQ(pair_cohesion_force(with_cohesion(constant(kConstantForce)), with_cohesion(Cohesion{}), kRadiusPair),
            kConstantAgainstNoneForce);
  const Material a = with_cohesion(perko(kPerkoHamakerA, kPerkoCleanlinessA, kPerkoSeparationAB));
  const Material b = with_cohesion(perko(kPerkoHamakerB, kPerkoCleanlinessB, kPerkoSeparationAB));
  expect_hand(pair_cohesion_force(a, b, kRadiusPair), kPerkoPairForce);
}

}  // namespace
}  // namespace demcheck::parameterisation
