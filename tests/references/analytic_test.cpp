// The closed forms of references/analytic against values computed by hand (arithmetic in the
// comments) and against the numbers physics.md sec. 7 and the paper print. The kinds' predictions built
// on them: tests/harness/kinds_predict_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demcheck/analytic/closed_forms.h"

namespace demcheck::analytic {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
// Relative tolerance on values hand-computed to 8+ digits.
constexpr double hand_rel = 1e-7;

void expect_rel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

// A number physics.md or the paper prints rounded: the closed form must round to it, i.e. lie within half
// a unit of its last printed digit (`unit`). A flat 1e-4 relative would reject correct values:
// 0.185340 prints as 0.1853, 2.1e-4 relative away.
void expect_printed(double actual, double printed, double unit) {
  EXPECT_NEAR(actual, printed, 0.5 * unit) << "printed " << printed;
}

// The paper's common material (Sunday et al. 2020, table 1): E = 0.5 MPa, nu = 0.3.
constexpr double young = 0.5e6, poisson = 0.3;
// E* = 0.5e6 / (2 (1 - 0.09)) = 0.5e6 / 1.82 = 274725.2747...
constexpr double same_material_young = 274725.2747252747;

TEST(EffectiveValues, RadiusAndMass) {
  // R = (1/0.5 + 1/0.5)^-1 = 0.25; plate: (1/0.5 + 0)^-1 = 0.5
  expect_rel(effective_radius(0.5, 0.5), 0.25, 1e-15);
  expect_rel(effective_radius(0.5, infinity), 0.5, 1e-15);
  // M = (1/1 + 1/3)^-1 = 0.75; fixed: m_i
  expect_rel(effective_mass(1.0, 3.0), 0.75, 1e-15);
  expect_rel(effective_mass(2.0, infinity), 2.0, 1e-15);
}

TEST(EffectiveValues, YoungAndShear) {
  expect_rel(effective_young(young, poisson, young, poisson), same_material_young, 1e-12);
  // Different materials: 1/E* = 0.91/1e6 + 0.75/2e6 = 9.1e-7 + 3.75e-7 = 1.285e-6 -> 778210.116...
  expect_rel(effective_young(1e6, 0.3, 2e6, 0.5), 778210.1167315175, 1e-12);
  // Corrected G* (physics.md eq. (10)): 1/G* = 2 * 2 (2 - 0.3)(1 + 0.3) / 0.5e6 = 2 * 2 * 2.21 / 0.5e6
  //   = 8.84 / 0.5e6 = 1.768e-5 -> G* = 56561.0859...
  expect_rel(effective_shear(young, poisson, young, poisson), 56561.08597285068, 1e-12);
  // The printed typo 2(2+nu)(1-nu) would give 1/G* = 4 * 2.3 * 0.7 / 0.5e6 = 1.288e-5 -> 77640,
  // 37% larger: make sure we are not using it.
  EXPECT_LT(effective_shear(young, poisson, young, poisson), 60000.0);
}

TEST(NormalStiffness, HertzStaticOverlapOnPlate) {
  // 1 kg sphere, r = 0.5, on a same-material plate: R = 0.5.
  // k_n = 4/3 * 274725.2747 * sqrt(0.5) = 4/3 * 194259.6 = 259013.4730
  const double k_n = hertz_stiffness(same_material_young, 0.5);
  expect_rel(k_n, 259013.4729621053, hand_rel);
  // d = (9.81 / 259013.47)^(2/3) = (3.78745e-5)^(2/3) = 1.127797e-3 (Chrono recorded 1.12780e-3)
  const double overlap = hertz_static_overlap(9.81, k_n);
  expect_rel(overlap, 1.127797432e-3, hand_rel);
  expect_printed(overlap, 1.12780e-3, 1e-8);
  expect_rel(flores_static_overlap(9.81, k_n), overlap, 1e-15);
}

TEST(NormalStiffness, HookeStaticOverlapOnPlate) {
  // E* sqrt(R) = 274725.27 * 0.70710678 = 194259.6; 15 * 1 * 1^2 / (16 * 194259.6) = 4.826004e-6;
  // (4.826004e-6)^(1/5) = 0.08644055; k_n = 16/15 * 194259.6 * 0.08644055 = 17911.414
  const double k_n = hooke_stiffness(same_material_young, 0.5, 1.0, 1.0);
  expect_rel(k_n, 17911.414062567, hand_rel);
  // d = 9.81 / 17911.414 = 5.476955e-4
  expect_rel(hooke_static_overlap(9.81, k_n), 5.476954508e-4, hand_rel);
  expect_printed(hooke_static_overlap(9.81, k_n), 5.477e-4, 1e-7);
}

TEST(NormalStiffness, DispatchByModel) {
  const PairStiffness plate{same_material_young, 0.5, 1.0, 1.0};
  expect_rel(static_overlap(NormalModel::hertz, 9.81, plate), 1.127797432e-3, hand_rel);
  expect_rel(static_overlap(NormalModel::flores, 9.81, plate), 1.127797432e-3, hand_rel);
  expect_rel(static_overlap(NormalModel::hooke, 9.81, plate), 5.476954508e-4, hand_rel);
}

TEST(HertzImpact, MaxOverlapAndContactTime) {
  // Two spheres r = 0.5, m = 1 at +-1 m/s: R = 0.25, M = 0.5, v = 2.
  // E* sqrt(R) = 274725.27 * 0.5 = 137362.64; 15 * 0.5 * 4 / (16 * 137362.64) = 30 / 2197802.2
  //   = 1.365e-5; (1.365e-5)^(2/5) = 0.011325387
  expect_rel(hertz_max_overlap(0.5, 0.25, same_material_young, 2.0), 0.011325387243, hand_rel);
  // M^2 / (R E*^2 v) = 0.25 / (0.25 * 7.5474e10 * 2) = 6.6248e-12; ^(1/5) = 5.8107816e-3;
  // * C = 2 (2/5) B(2/5, 1/2) (15/16)^(2/5) = 2.8682657 (B(2/5, 1/2) = 3.6790940: Gamma(0.4) = 2.2181595,
  // Gamma(0.5) = 1.7724539, Gamma(0.9) = 1.0686287) = 0.016666866. The paper's rounded 2.87 gave
  // 0.016676943, 6.0e-4 high.
  expect_rel(hertz_contact_time(0.5, 0.25, same_material_young, 2.0), 0.016666865613, hand_rel);
}

TEST(HookeImpact, MaxOverlapAndContactTime) {
  // M = 0.5 kg, k_n = 2000 N/m, v = 2 m/s: w_n = sqrt(4000) = 63.245553 rad/s.
  // Undamped: d_max = v / w_n = 0.031622777 m (physics.md eq. (71b) at xi = 0).
  expect_rel(hooke_max_overlap(0.5, 2000.0, 0.0, 2.0), 0.0316227766017, 1e-12);
  // xi = 0.5: g_n = 0.5 sqrt(4 * 0.5 * 2000) = 31.622777; d_max = (v / w_n) exp(-0.5 / 0.8660254
  //   * atan(0.8660254 / 0.5)) = 0.031622777 * exp(-0.57735 * 1.0471976) = 0.031622777 * 0.5462950
  //   = 0.017275302 m; t_c = pi / (w_n 0.8660254) = 0.057357372 s (eq. (58)).
  expect_rel(hooke_max_overlap(0.5, 2000.0, 31.622776601684, 2.0), 0.017275302000, 1e-9);
  expect_rel(hooke_contact_time(0.5, 2000.0, 31.622776601684), 0.057357372095, 1e-9);
  // Critical damping: the overlap never returns, no maximum in this form.
  EXPECT_TRUE(std::isnan(hooke_max_overlap(0.5, 2000.0, 63.245553203368, 2.0)));
}

TEST(ImpactForce, PeakOfHookeAndHertz) {
  // Undamped Hooke: k_n x_max = v sqrt(k_n M) = 2 sqrt(1000) N.
  expect_rel(hooke_peak_force(0.5, 2000.0, 0.0, 2.0), 63.245553203368, 1e-12);
  // xi = 0.25: an independent Runge-Kutta integration of M x'' = -k x - g x' (step 1e-7 s), the
  // largest k x + g x' over the contact: 51.2734070 N.
  expect_rel(hooke_peak_force(0.5, 2000.0, 15.8113883008419, 2.0), 51.2734070, 1e-7);
  // From xi = 1/2 on, the largest force is the dashpot's at the first instant: no stationary peak.
  EXPECT_TRUE(std::isnan(hooke_peak_force(0.5, 2000.0, 31.622776601684, 2.0)));
  // Elastic Hertz, test 3 (M = 0.5 kg, R = 0.25 m, E* = 0.5 MPa / (2 (1 - 0.09)), v = 2 m/s): energy
  // balance 2/5 k_n d^(5/2) = M v^2 / 2 gives k_n d^(3/2) = 5/4 M v^2 / d_max = 2.5 / 0.0113253872 N.
  expect_rel(hertz_peak_force(0.5, 0.25, 0.5e6 / 1.82, 2.0), 2.5 / 0.011325387243248, 1e-9);
}

TEST(FloresImpact, RestitutionOfTheLaw) {
  // Small damping, by hand (physics.md eq. (71a)): e' = sqrt(1 - 4c/3) + O(c^2), c = 8/5 (1-e)/e.
  // e = 0.9999: c = 1.6e-4 / 0.9999 = 1.600160e-4; 1 - 4c/3 = 0.999786645; sqrt = 0.99989332.
  expect_rel(flores_restitution(0.9999, 2.0, 2.0), 0.99989332, 1e-7);
  // e = 1 is clamped to 1 - eps: no damping, e' = 1.
  EXPECT_NEAR(flores_restitution(1.0, 2.0, 2.0), 1.0, 1e-9);
  // An impact slower than its v_o is damped less: c scales with v / v_o (eq. (71a)).
  EXPECT_GT(flores_restitution(0.5, 1.0, 2.0), flores_restitution(0.5, 2.0, 2.0));
  EXPECT_EQ(flores_restitution(0.5, 4.0, 4.0), flores_restitution(0.5, 2.0, 2.0));  // v_o = v: scale-free
  // Below e = 0.8 the law returns less than e (Flores et al. 2011): e = 0.5 gives 0.4704448, from an
  // independent integration (a Python RK4 at steps 1e-4 and 5e-5 agreeing to 1e-13).
  expect_rel(flores_restitution(0.5, 2.0, 2.0), 0.47044477932665, 1e-10);
}

TEST(ObliqueImpact, ThresholdSpinAndTangentialRestitution) {
  // atan(3.5 * 0.3 * 2) = atan(2.1) = 64.5367 deg (physics.md: 64.54)
  expect_printed(threshold_angle(0.3, 1.0) / deg, 64.54, 0.01);
  expect_rel(threshold_angle(0.3, 1.0) / deg, 64.5366549381, hand_rel);
  // 2.5 * 0.3 * 2 * 1 / 0.5 = 3 rad/s (physics.md)
  expect_rel(spin_after(0.3, 1.0, 1.0, 0.5), 3.0, 1e-15);
  expect_rel(spin_after(0.3, 1.0, -1.0, 0.5), 3.0, 1e-15);  // magnitude
  // e_t(70 deg) = 1 - 0.6 / tan(70 deg) = 1 - 0.6 / 2.7474774 = 0.78161786
  expect_rel(tangential_restitution(0.3, 1.0, 70.0 * deg), 0.78161785944, hand_rel);
  // At the threshold: 1 - 0.6 / 2.1 = 0.714285... = 5/7, the rigid rolling value: continuous.
  expect_rel(tangential_restitution(0.3, 1.0, threshold_angle(0.3, 1.0)), 5.0 / 7.0, 1e-12);
  EXPECT_TRUE(std::isnan(tangential_restitution(0.3, 1.0, 60.0 * deg)));
}

TEST(Sliding, DistanceAndStopTime) {
  // 25 / (2 * 0.5 * 9.81) = 25 / 9.81 = 2.548420 m (physics.md: 2.5484)
  expect_printed(sliding_distance(5.0, 0.5, 9.81), 2.5484, 1e-4);
  expect_rel(sliding_distance(5.0, 0.5, 9.81), 2.5484199796, hand_rel);
  // 5 / (0.5 * 9.81) = 1.019368 s
  expect_rel(sliding_stop_time(5.0, 0.5, 9.81), 1.0193679918, hand_rel);
}

TEST(Rolling, SpecNumbers) {
  // I = 0.4 * 1 * 0.25 = 0.1; M_r = 0.2 * 0.5 * 9.81 = 0.981
  const double inertia = solid_sphere_inertia(1.0, 0.5);
  expect_rel(inertia, 0.1, 1e-15);
  const RollingPrediction r = rolling(1.0, 0.3, 0.2, 0.5, 1.0, 9.81, inertia);
  expect_rel(r.rolling_torque, 0.981, 1e-15);
  // dv/dt = -2.943; dw/dt = (1.4715 - 0.981) / 0.1 = 4.905; t1 = 1 / (2.943 + 4.905 * 0.5)
  //   = 1 / 5.3955 = 0.1853396 s; v1 = 1 - 2.943 * 0.1853396 = 0.4545454 m/s (= 5/11)
  expect_printed(r.slip_end_time, 0.1853, 1e-4);
  expect_rel(r.slip_end_time, 0.18533963488, hand_rel);
  expect_printed(r.slip_end_speed, 0.4545, 1e-4);
  expect_rel(r.slip_end_speed, 5.0 / 11.0, 1e-12);
  // a = 0.981 / (0.5 * (1 + 0.1 / 0.25)) = 0.981 / 0.7 = 1.4014286; t = 0.1853396 + 0.4545455 /
  //   1.4014286 = 0.1853396 + 0.3243443 = 0.5096840 s (physics.md: 0.5097)
  expect_printed(r.stop_time, 0.5097, 1e-4);
  expect_rel(r.stop_time, 0.50968399592, hand_rel);
  // x = 0.1853396 - 0.5 * 2.943 * 0.1853396^2 + 0.4545455^2 / (2 * 1.4014286)
  //   = 0.1853396 - 0.0505476 + 0.0737151 = 0.2085071 m
  expect_rel(r.stop_distance, 0.20850708924, hand_rel);
}

TEST(Rolling, TorqueTooLargeToSpinUp) {
  // mu_r = 0.4 > mu = 0.3: M_r = 0.4 * 0.5 * 9.81 > mu m g r; slides to rest: 1 / 2.943 s.
  const RollingPrediction r = rolling(1.0, 0.3, 0.4, 0.5, 1.0, 9.81, 0.1);
  expect_rel(r.stop_time, 1.0 / 2.943, 1e-12);
  expect_rel(r.stop_distance, 1.0 / (2.0 * 2.943), 1e-12);
  EXPECT_EQ(r.slip_end_speed, 0.0);
}

TEST(Spinning, HertzContactRadiusAndStopTime) {
  // r_c = sqrt(2 * 0.5 * 1.1277974e-3 - (1.1277974e-3)^2) = sqrt(1.1277974e-3 - 1.27193e-6)
  //   = sqrt(1.1265255e-3) = 0.0335638 m (physics.md sec. 5)
  const double r_c = flat_contact_radius(0.5, 1.127797432e-3);
  expect_printed(r_c, 0.03356, 1e-5);
  expect_rel(r_c, 0.033563752849, hand_rel);
  // M_t = 0.2 * 0.0335638 * 9.81 = 0.0658521 N m; t = 0.1 * 1 / 0.0658521 = 1.518555 s
  const double torque = spinning_torque(0.2, r_c, 9.81);
  expect_rel(torque, 0.06585208309, hand_rel);
  expect_printed(spin_stop_time(0.1, 1.0, torque), 1.519, 1e-3);
  expect_rel(spin_stop_time(0.1, 1.0, torque), 1.51855484759, hand_rel);
}

TEST(Cohesion, ForcesAndHold) {
  // DMT: 4 * sqrt(0.25) = 2 N; Perko: 4.3e-20 * 0.64 / (48 * 2.25e-20) * 0.25
  //   = 2.752e-20 / 1.08e-18 * 0.25 = 0.0254815 * 0.25 = 6.37037e-3 N
  Cohesion dmt;
  dmt.model = CohesionModel::dmt;
  dmt.dmt_coefficient = 4.0;
  expect_rel(cohesion_force(dmt, 0.25), 2.0, 1e-15);
  Cohesion perko;
  perko.model = CohesionModel::perko;
  perko.hamaker = 4.3e-20;
  perko.cleanliness = 0.8;
  perko.separation = 1.5e-10;
  expect_rel(cohesion_force(perko, 0.25), 6.3703703704e-3, 1e-9);
  Cohesion constant;
  constant.model = CohesionModel::constant;
  constant.constant_force = 10.0;
  EXPECT_EQ(cohesion_force(constant, 0.25), 10.0);
  EXPECT_EQ(cohesion_force(Cohesion{}, 0.25), 0.0);
  // physics.md sec. 7.2: F_c = 10 N, m = 1 kg
  EXPECT_EQ(cohesion_holds(10.0, 1.0, 8.0), Hold::holds);
  EXPECT_EQ(cohesion_holds(10.0, 1.0, 10.0), Hold::knife_edge);
  EXPECT_EQ(cohesion_holds(10.0, 1.0, 10.1), Hold::separates);
  EXPECT_EQ(cohesion_holds(10.0, 1.0, 12.0), Hold::separates);
  // 10 - 1 * 8 = 2 N elastic; net -8 N
  EXPECT_DOUBLE_EQ(settled_elastic_force(10.0, 1.0, 8.0), 2.0);
  EXPECT_DOUBLE_EQ(settled_net_force(1.0, 8.0), -8.0);
}

TEST(TimeStep, HookeContactTime) {
  // e = 0.3 on the plate: k_n = 17911.414; (pi / ln 0.3)^2 = (3.14159 / -1.2039728)^2 = 6.80866;
  // g_n = sqrt(4 * 17911.414 / 7.80866) = sqrt(9175.1) = 95.78657; xi = 95.78657 / sqrt(71645.66)
  //   = 95.78657 / 267.6671 = 0.3578571; t_c = pi sqrt(1 / (17911.414 * (1 - 0.128062)))
  //   = pi * 0.00800179 = 0.0251387 s
  const double k_n = 17911.414062567103;
  const double g_n = hooke_damping(1.0, k_n, 0.3);
  expect_rel(g_n, 95.78656685, hand_rel);
  expect_rel(hooke_damping_ratio(g_n, 1.0, k_n), 0.3578571305, hand_rel);
  expect_rel(hooke_contact_time(1.0, k_n, g_n), 0.02513865658, hand_rel);
  // e = 1: no damping, t_c = pi sqrt(1 / 17911.414) = pi * 0.00747195 = 0.0234739 s
  EXPECT_EQ(hooke_damping(1.0, k_n, 1.0), 0.0);
  expect_rel(hooke_contact_time(1.0, k_n, 0.0), pi / std::sqrt(k_n), 1e-15);
  // e = 0: ln(eps) = ln(2.22e-16) = -36.0437: xi = 1 / sqrt(1 + (pi / 36.0437)^2)
  //   = 1 / sqrt(1.0075969) = 0.9962230: finite
  const double g_zero = hooke_damping(1.0, k_n, 0.0);
  EXPECT_TRUE(std::isfinite(hooke_contact_time(1.0, k_n, g_zero)));
  expect_rel(hooke_damping_ratio(g_zero, 1.0, k_n), 0.9962230067, hand_rel);
}

}  // namespace
}  // namespace demcheck::analytic
