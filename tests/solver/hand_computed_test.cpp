// The solver's effective values, stiffnesses, damping and cohesion against the numbers computed by
// hand in tests/support/hand_computed.h (the arithmetic is there). references/parameterisation,
// which writes the same formulas apart, is pinned to the same numbers in
// tests/references/parameterisation_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/hand_computed.h"
#include "demcheck/solver/cohesion_models.h"
#include "demcheck/solver/contact.h"
#include "demcheck/solver/damping.h"
#include "demcheck/solver/material.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/tangential.h"

namespace demcheck::solver {
namespace {

using namespace demcheck::hand_computed;

void expect_hand(double actual, double expected) {
  EXPECT_NEAR(actual, expected, kRelativeTolerance * std::abs(expected)) << "hand-computed " << expected;
}

Material bead() {
  Material m;
  m.young = kYoung;
  m.poisson = kPoisson;
  m.restitution = kRestitution;
  return m;
}

PairProperties pair_of_beads() {
  return {kEffectiveYoung, kEffectiveShear, kRadiusPair, kMass, kRestitution, kCharacteristicVelocity};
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

TEST(SolverHandComputed, EffectiveYoungAndShear) {
  expect_hand(effective_young(bead(), bead()), kEffectiveYoung);
  // Mindlin's 2(2 - nu)(1 + nu), not the paper's 2(2 + nu)(1 - nu) (77639.76 Pa).
  expect_hand(effective_shear(bead(), bead()), kEffectiveShear);
}

TEST(SolverHandComputed, NormalStiffness) {
  expect_hand(hertz_stiffness(kEffectiveYoung, kRadiusPair), kHertzStiffnessPair);
  expect_hand(hertz_stiffness(kEffectiveYoung, kRadiusPlate), kHertzStiffnessPlate);
  expect_hand(hooke_stiffness(kEffectiveYoung, kRadiusPair, kMass, kCharacteristicVelocity), kHookeStiffness);
}

TEST(SolverHandComputed, NormalDamping) {
  expect_hand(hooke_damping(kMass, kHookeStiffness, kRestitution), kHookeDamping);
  expect_hand(hertz_damping_factor(kRestitution), kHertzDampingFactor);
  expect_hand(hertz_damping(kMass, kHertzStiffnessPair, kRestitution), kHertzDamping);
  expect_hand(flores_damping(kHertzStiffnessPair, kRestitution), kFloresDampingFactor);
}

TEST(SolverHandComputed, MindlinTangential) {
  const TangentialParameters t = mindlin_tangential(kEffectiveShear, kRadiusPair, kMass, kRestitution);
  expect_hand(t.stiffness, kMindlinStiffness);
  expect_hand(t.damping, kMindlinDamping);
}

// The laws the registries compose for a pair (build_contact_law) carry the same numbers.
TEST(SolverHandComputed, ContactLawOfEachNormalModel) {
  const ContactLaw hooke = build_contact_law(NormalModel::hooke, pair_of_beads());
  expect_hand(hooke.normal.stiffness, kHookeStiffness);
  expect_hand(hooke.normal.damping, kHookeDamping);
  const ContactLaw hertz = build_contact_law(NormalModel::hertz, pair_of_beads());
  expect_hand(hertz.normal.stiffness, kHertzStiffnessPair);
  expect_hand(hertz.normal.damping, kHertzDamping);
  expect_hand(hertz.tangential.stiffness, kMindlinStiffness);
  expect_hand(hertz.tangential.damping, kMindlinDamping);
  const ContactLaw flores = build_contact_law(NormalModel::flores, pair_of_beads());
  expect_hand(flores.normal.stiffness, kHertzStiffnessPair);
  expect_hand(flores.normal.damping, kFloresDampingFactor);
}

TEST(SolverHandComputed, CohesionOfOneMaterial) {
  expect_hand(cohesion_force(dmt(kDmtCoefficient), kRadiusPair), kDmtForce);
  expect_hand(cohesion_force(perko(kHamaker, kCleanliness, kSeparation), kRadiusPair), kPerkoForce);
  EXPECT_EQ(cohesion_force(constant(kConstantForce), kRadiusPair), kConstantForce);
  EXPECT_EQ(cohesion_force(Cohesion{}, kRadiusPair), 0.0);
}

TEST(SolverHandComputed, CohesionOfTwoMaterialsOfDifferentLaws) {
  expect_hand(pair_cohesion_force(constant(kConstantForce), dmt(kDmtCoefficient), kRadiusPair),
              kConstantAgainstDmtForce);
  expect_hand(pair_cohesion_force(dmt(kDmtCoefficient), constant(kConstantForce), kRadiusPair),
              kConstantAgainstDmtForce);
  EXPECT_EQ(pair_cohesion_force(constant(kConstantForce), Cohesion{}, kRadiusPair), kConstantAgainstNoneForce);
}

TEST(SolverHandComputed, CohesionOfTwoPerkoMaterials) {
  const Cohesion a = perko(kPerkoHamakerA, kPerkoCleanlinessA, kPerkoSeparationAB);
  const Cohesion b = perko(kPerkoHamakerB, kPerkoCleanlinessB, kPerkoSeparationAB);
  expect_hand(pair_cohesion_force(a, b, kRadiusPair), kPerkoPairForce);
  // Not the per-parameter minimum (b's A with a's S), which is below both materials' forces.
  EXPECT_GT(pair_cohesion_force(a, b, kRadiusPair), kPerkoPerParameterForce * (1.0 + 1e-3));
}

// Through make_pair_law: the pair's F_c is a constant of its law, the force rule's.
TEST(SolverHandComputed, CohesionOfAPairLaw) {
  Body i, j;
  i.radius = j.radius = 0.5;
  i.mass = j.mass = 1.0;
  i.material = j.material = bead();
  i.material.cohesion = constant(kConstantForce);
  j.material.cohesion = dmt(kDmtCoefficient);
  const PairLaw pair = make_pair_law(i, j, Settings{});
  expect_hand(contact_coefficients(pair).cohesion, kConstantAgainstDmtForce);
  j.material.cohesion = Cohesion{};
  EXPECT_EQ(contact_coefficients(make_pair_law(i, j, Settings{})).cohesion, kConstantAgainstNoneForce);
}

}  // namespace
}  // namespace demcheck::solver
