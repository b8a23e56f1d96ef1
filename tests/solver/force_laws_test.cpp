// Each force law against values computed by hand (arithmetic in the comments).
// Common pair: two spheres r = 0.5 m, m = 1 kg, E = 0.5 MPa, nu = 0.3 (the paper's two-body material).
//   E* = 1 / (2 (1 - 0.09) / 0.5e6) = 0.5e6 / 1.82 = 274725.2747 Pa
//   G* = 1 / (2 * 2 (2 - 0.3)(1 + 0.3) / 0.5e6) = 0.5e6 / 8.84 = 56561.0860 Pa
//   R = (1/0.5 + 1/0.5)^-1 = 0.25 m, M = (1/1 + 1/1)^-1 = 0.5 kg
#include <gtest/gtest.h>

#include <cmath>

#include "demcheck/solver/cohesion_models.h"
#include "demcheck/solver/material.h"
#include "demcheck/solver/normal.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/spinning.h"

namespace demcheck::solver {
namespace {

constexpr double kYoungEff = 274725.27472527473;
constexpr double kShearEff = 56561.085972850678;

// The pair above, at restitution e: E*, G*, R = 0.25 m, M = 0.5 kg, v_c = 1 m/s.
PairProperties pair_at(double restitution) { return {kYoungEff, kShearEff, 0.25, 0.5, restitution, 1.0}; }

NormalParameters normal_law(NormalModel model, double restitution) {
  return build_contact_law(model, pair_at(restitution)).normal;
}

Material bead() {
  Material m;
  m.young = 0.5e6;
  m.poisson = 0.3;
  m.restitution = 0.5;
  m.friction = 0.3;
  return m;
}

TEST(Mixing, EffectiveValuesOfTwoEqualSpheres) {
  EXPECT_NEAR(effective_young(bead(), bead()), kYoungEff, 1e-9);
  EXPECT_NEAR(effective_shear(bead(), bead()), kShearEff, 1e-9);
  EXPECT_DOUBLE_EQ(effective_radius(0.5, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(effective_mass(1.0, 1.0), 0.5);
  // A plate: infinite radius and mass leave the sphere's own values.
  EXPECT_DOUBLE_EQ(effective_radius(0.5, kInfinity), 0.5);
  EXPECT_DOUBLE_EQ(effective_mass(1.0, kInfinity), 1.0);
}

TEST(Mixing, DifferentMaterials) {
  // E_i = 1 MPa, nu_i = 0.25; E_j = 0.5 MPa, nu_j = 0.3:
  // 1/E* = (1 - 0.0625)/1e6 + 0.91/0.5e6 = 0.9375e-6 + 1.82e-6 = 2.7575e-6 -> E* = 362647.3255
  Material a = bead(), b = bead();
  a.young = 1e6;
  a.poisson = 0.25;
  EXPECT_NEAR(effective_young(a, b), 1.0 / 2.7575e-6, 1e-6);
  // 1/G* = 2 (1.75)(1.25)/1e6 + 2 (1.7)(1.3)/0.5e6 = 4.375e-6 + 8.84e-6 = 13.215e-6
  EXPECT_NEAR(effective_shear(a, b), 1.0 / 13.215e-6, 1e-6);
  // Coefficients mix by the minimum (physics.md eq. (11)).
  a.restitution = 0.9;
  a.friction = 0.1;
  b.rolling_friction = 0.2;
  a.rolling_friction = 0.05;
  const PairCoefficients p = mix(a, b, 0.25);
  EXPECT_DOUBLE_EQ(p.restitution, 0.5);
  EXPECT_DOUBLE_EQ(p.friction, 0.1);
  EXPECT_DOUBLE_EQ(p.rolling_friction, 0.05);
}

TEST(NormalForce, HertzElasticAndDamping) {
  // k_n = 4/3 E* sqrt(0.25) = 4/3 * 274725.2747 * 0.5 = 183150.1832 N/m^1.5
  const NormalParameters p = normal_law(NormalModel::hertz, 0.5);
  EXPECT_NEAR(p.stiffness, 183150.18315, 1e-4);
  // g_n = -2 ln 0.5 / sqrt(ln^2 0.5 + pi^2) sqrt(5/6) sqrt(1.5 * 0.5 * 183150.18)
  //     = 1.386294 / 3.217132 * 0.912871 * 370.6327 = 145.79001
  EXPECT_NEAR(p.damping, 145.79001, 1e-4);
  // delta = 1e-3, approaching at 0.2 m/s (v . n = -0.2):
  // elastic = 183150.18 * (1e-3)^1.5 = 183150.18 * 3.1622777e-5 = 5.7917173 N
  // dissipative = 145.79001 * (1e-3)^0.25 * 0.2 = 145.79001 * 0.17782794 * 0.2 = 5.1851074 N
  const NormalForce f = normal_force(p, 1e-3, -0.2, 0.0, false);
  EXPECT_NEAR(f.elastic, 5.7917173, 1e-6);
  EXPECT_NEAR(f.dissipative, 5.1851074, 1e-6);
}

TEST(NormalForce, HookeStiffnessDampingForce) {
  // k_n = 16/15 E* sqrt(R) (15 M v_c^2 / (16 E* sqrt(R)))^(1/5), v_c = 1:
  //     = 16/15 * 274725.27 * 0.5 * (7.5 / 2197802.2)^(0.2) = 146520.15 * 0.0806521 = 11817.126 N/m
  const NormalParameters p = normal_law(NormalModel::hooke, 0.5);
  EXPECT_NEAR(p.stiffness, 11817.126, 1e-3);
  // g_n = sqrt(4 * 0.5 * 11817.126 / (1 + (pi / ln 0.5)^2)) = sqrt(23634.25 / 21.542569) = 33.122646
  EXPECT_NEAR(p.damping, 33.122646, 1e-5);
  // F = 11817.126 * 1e-3 + 33.122646 * 0.2 = 11.817126 + 6.624529 = 18.441655 N
  const NormalForce f = normal_force(p, 1e-3, -0.2, 0.0, false);
  EXPECT_NEAR(f.total(), 18.441655, 1e-5);
}

TEST(NormalForce, FloresHysteresisDamping) {
  // c_n = 8/5 k_n (1 - e) / (e v_o) = 1.6 * 183150.18 * 0.5 / (0.5 * 2) = 146520.15 (v_o = 2 m/s)
  // F = k_n d^1.5 + c_n d^1.5 * 0.2 = 5.7917173 + 146520.15 * 3.1622777e-5 * 0.2 = 5.7917173 + 0.9266748
  const NormalParameters p = normal_law(NormalModel::flores, 0.5);
  const NormalForce f = normal_force(p, 1e-3, -0.2, 2.0, false);
  EXPECT_NEAR(f.total(), 6.7183921, 1e-6);
  // e is clamped to [0.01, 1 - eps]: e = 0 behaves as e = 0.01 -> factor 1.6 k (0.99/0.01) = 158.4 k
  EXPECT_NEAR(normal_law(NormalModel::flores, 0.0).damping, 158.4 * p.stiffness, 1e-6 * p.stiffness);
}

TEST(NormalForce, RestitutionLimits) {
  // e = 1: no damping at all; e = 0: finite, near-critical damping (ln eps, physics.md eq. (23)).
  EXPECT_EQ(normal_law(NormalModel::hooke, 1.0).damping, 0.0);
  EXPECT_EQ(normal_law(NormalModel::hertz, 1.0).damping, 0.0);
  const NormalParameters zero = normal_law(NormalModel::hooke, 0.0);
  const double critical = std::sqrt(4.0 * 0.5 * zero.stiffness);
  EXPECT_TRUE(std::isfinite(zero.damping));
  // xi = 1 / sqrt(1 + (pi / ln eps)^2), ln eps = -36.0437: xi = 1/sqrt(1.0075968) = 0.9962230
  EXPECT_NEAR(zero.damping / critical, 0.9962230, 1e-6);
}

TEST(NormalForce, NoTensionClampsTheAttractiveEnd) {
  // Separating fast at small overlap: Hooke 11817 * 1e-5 - 33.12 * 0.5 < 0 is attractive.
  const NormalParameters p = normal_law(NormalModel::hooke, 0.5);
  EXPECT_LT(normal_force(p, 1e-5, 0.5, 0.0, false).total(), 0.0);
  EXPECT_EQ(normal_force(p, 1e-5, 0.5, 0.0, true).total(), 0.0);
}

TEST(SubModelRegistry, TangentialLawOfEachNormalModel) {
  // Hertz and Flores share the Mindlin tangential law: k_t = 8 G* sqrt(R) = 8 * 56561.086 * 0.5
  const PairProperties pair = pair_at(0.5);
  EXPECT_NEAR(build_contact_law(NormalModel::hertz, pair).tangential.stiffness, 226244.3439, 1e-3);
  EXPECT_NEAR(build_contact_law(NormalModel::flores, pair).tangential.stiffness, 226244.3439, 1e-3);
  // g_t = 0.4309 (the factor -2 ln e/sqrt(...) sqrt(5/6) at e = 0.5) * sqrt(0.5 * 226244.34) = 132.30228
  EXPECT_NEAR(build_contact_law(NormalModel::hertz, pair).tangential.damping, 132.30228, 1e-4);
  // Hooke: k_t = k_n, g_t = g_n.
  const ContactLaw hooke = build_contact_law(NormalModel::hooke, pair);
  EXPECT_EQ(hooke.tangential.stiffness, hooke.normal.stiffness);
  EXPECT_EQ(hooke.tangential.damping, hooke.normal.damping);
}

TEST(Cohesion, ConstantDmtPerko) {
  Cohesion c;
  EXPECT_EQ(cohesion_force(c, 0.25), 0.0);
  c.model = CohesionModel::constant;
  c.constant_force = 10.0;
  EXPECT_EQ(cohesion_force(c, 0.25), 10.0);
  c.model = CohesionModel::dmt;
  c.dmt_coefficient = 4.0;
  EXPECT_DOUBLE_EQ(cohesion_force(c, 0.25), 2.0);  // 4 * sqrt(0.25)
  // Perko: A S^2 / (48 Omega^2) R = 4.3e-20 * 0.64 / (48 * 2.25e-20) * 0.25 = 0.0063703704 N
  c.model = CohesionModel::perko;
  c.hamaker = 4.3e-20;
  c.cleanliness = 0.8;
  c.separation = 1.5e-10;
  EXPECT_NEAR(cohesion_force(c, 0.25), 0.0063703704, 1e-10);
}

TEST(Spinning, ContactRadius) {
  // Two equal spheres, d = 1e-3: x_c = 0 + 0.999/2 = 0.4995, r_c = sqrt(0.25 - 0.24950025) = 0.0223551
  ContactGeometry g;
  g.radius_i = g.radius_j = 0.5;
  g.overlap = 1e-3;
  EXPECT_NEAR(contact_radius(g), 0.02235509, 1e-8);
  // Flat plate: r_c = sqrt(2 * 0.5 * 1e-3 - 1e-6) = sqrt(9.99e-4) = 0.0316070
  g.j_is_plate = true;
  EXPECT_NEAR(contact_radius(g), 0.03160696, 1e-8);
}

}  // namespace
}  // namespace demcheck::solver
