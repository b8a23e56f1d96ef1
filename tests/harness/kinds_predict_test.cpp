// Each kind's closed-form predictions (harness/kinds/<kind>/predict.cpp) on hand-built cases, against
// values computed by hand (arithmetic in the comments; the closed forms themselves:
// tests/references/analytic_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/bodies.h"
#include "harness/kinds/kinds.h"

namespace demcheck::kinds {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
// Relative tolerance on values hand-computed to 8+ digits.
constexpr double hand_rel = 1e-7;
// The paper's common material (Sunday et al. 2020, table 1): E = 0.5 MPa, nu = 0.3.
constexpr double young = 0.5e6, poisson = 0.3;

void expect_rel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

Material paper_material(double restitution, double friction) {
  Material m;
  m.name = "paper";
  m.young = young;
  m.poisson = poisson;
  m.restitution = restitution;
  m.friction = friction;
  return m;
}

BodySpec sphere(const std::string& name, Vec3 position, Vec3 velocity = Vec3::Zero()) {
  return test::paper_sphere(name, "paper", position, velocity);
}

BodySpec plate() { return test::fixed_plate("paper"); }

Case make_case(TestKind kind, NormalModel model, Material material, std::vector<BodySpec> bodies,
               Vec3 gravity = Vec3::Zero()) {
  Case c;
  c.kind = kind;
  c.model = model;
  c.materials["paper"] = material;
  c.bodies = std::move(bodies);
  c.gravity = gravity;
  return c;
}

const Vec3 down(0.0, 0.0, -9.81);

TEST(Predict, NormalImpactHertzElastic) {
  const Case c = make_case(TestKind{"normal_impact"}, NormalModel::hertz, paper_material(1.0, 0.3),
                           {sphere("a", Vec3(-0.6, 0, 0), Vec3(1, 0, 0)),
                            sphere("b", Vec3(0.6, 0, 0), Vec3(-1, 0, 0))});
  const auto p = predict(c);
  ASSERT_EQ(p.size(), 4u);  // e_out, contact_time, max_overlap, peak_normal_force
  EXPECT_EQ(p.at("e_out").value, 1.0);
  // R = 0.25, M = 0.5, v = 2: the values of HertzImpact.MaxOverlapAndContactTime
  expect_rel(p.at("max_overlap").value, 0.011325387243, hand_rel);
  expect_rel(p.at("contact_time").value, 0.016666865613, hand_rel);
  // physics.md eq. (69a): 4/3 E* sqrt(R) d^(3/2), E* = E / (2 (1 - nu^2)) = 274725.27 Pa: 219.39 N, which
  // is also 1/2 M v^2 = 2/5 F_max d_max (the energy of the impact stored at the peak).
  expect_rel(p.at("peak_normal_force").value, 4.0 / 3.0 * 274725.2747 * 0.5 * std::pow(0.011325387243, 1.5), hand_rel);
  expect_rel(p.at("peak_normal_force").value, 0.5 * 0.5 * 4.0 / (0.4 * 0.011325387243), hand_rel);
}

TEST(Predict, NormalImpactMixesRestitutionByMinimum) {
  Case c = make_case(TestKind{"normal_impact"}, NormalModel::hooke, paper_material(0.7, 0.3),
                     {sphere("a", Vec3(-0.6, 0, 0), Vec3(1, 0, 0)),
                      sphere("b", Vec3(0.6, 0, 0), Vec3(-1, 0, 0))});
  c.materials["soft"] = paper_material(0.5, 0.3);
  c.bodies[1].material = "soft";
  const auto p = predict(c);
  ASSERT_EQ(p.size(), 4u);  // e', and the damped linear contact's duration, largest overlap and peak force
  EXPECT_EQ(p.at("e_out").value, 0.5);  // min(0.7, 0.5)
  EXPECT_NE(p.at("contact_time").note.find("physics.md eq. (58)"), std::string::npos);
  EXPECT_NE(p.at("max_overlap").note.find("physics.md eq. (71b)"), std::string::npos);
  EXPECT_NE(p.at("e_out").note.find("physics.md eq. (68)"), std::string::npos);
}

TEST(Predict, ObliqueImpactAboveAndBelowThreshold) {
  const double tan70 = 2.7474774194546216;  // tan(70 deg)
  // v = (tan 70, 0, -1): v_n = 1, phi = 70 deg from the plate normal +z.
  const Case above = make_case(TestKind{"oblique_impact"}, NormalModel::hertz,
                               paper_material(1.0, 0.3),
                               {sphere("ball", Vec3(0, 0, 0.6), Vec3(tan70, 0, -1)), plate()});
  const auto p = predict(above);
  ASSERT_EQ(p.size(), 4u);  // omega_out, e_t and their signed forms
  expect_rel(p.at("omega_out").value, 3.0, 1e-12);  // 5/2 * 0.3 * 2 * 1 / 0.5
  expect_rel(p.at("e_t").value, 0.78161785944, hand_rel);
  // phi = 30 deg < 64.54: no closed form for a compliant contact.
  Case below = above;
  below.bodies[0].velocity = Vec3(std::tan(30.0 * deg), 0, -1);
  EXPECT_TRUE(predict(below).empty());
  // The sweep metrics are reported beside the rigid-body threshold angle.
  const auto sweep = predict_sweep({below, above});
  ASSERT_EQ(sweep.size(), 2u);
  expect_rel(sweep.at("onset_full_sliding_deg").value, 64.5366549381, hand_rel);
  expect_rel(sweep.at("omega_saturation_deg").value, 64.5366549381, hand_rel);
  // Cases with different friction share no threshold.
  Case other = above;
  other.materials["paper"].friction = 0.5;
  EXPECT_TRUE(predict_sweep({above, other}).empty());
  EXPECT_TRUE(predict_sweep({}).empty());
}

// Test 5's box: 1 kg, a 1 m cube pushed at 5 m/s, of material "paper".
BodySpec sliding_box() {
  BodySpec box;
  box.name = "box";
  box.shape = Shape::box;
  box.material = "paper";
  box.mass = 1.0;
  box.half_extents = Vec3(0.5, 0.5, 0.5);
  box.velocity = Vec3(5, 0, 0);
  return box;
}

TEST(Predict, Sliding) {
  const BodySpec box = sliding_box();
  const Case c = make_case(TestKind{"sliding"}, NormalModel::hooke, paper_material(0.0, 0.5),
                           {plate(), box}, down);
  const auto p = predict(c);
  // To the stop speed v_s = 1e-3 m/s (physics.md eqs. (77a), (78a)): (25 - 1e-6) / 9.81 = 2.5484198777 m,
  // (5 - 1e-3) / 4.905 = 1.0191641182 s
  expect_rel(p.at("distance").value, 2.5484198777, hand_rel);
  expect_rel(p.at("stop_time").value, 1.0191641182, hand_rel);
}

// physics.md eq. (77b): with 5 N of cohesion at each of the box's four corners, the elastic force the
// repulsive-load rule (33) acts on is m g + 4 F_c = 29.81 N: (25 - 1e-6) / (2 0.5 29.81) = 0.83864472 m
// and (5 - 1e-3) / (0.5 29.81) = 0.33539081 s. The net-load rule (33a) keeps (77), (78).
TEST(Predict, SlidingWithCohesion) {
  const BodySpec box = sliding_box();
  Material m = paper_material(0.0, 0.5);
  m.cohesion.model = CohesionModel::constant;
  m.cohesion.constant_force = 5.0;
  Case c = make_case(TestKind{"sliding"}, NormalModel::hooke, m, {plate(), box}, down);
  expect_rel(predict(c).at("distance").value, 0.83864471653807, hand_rel);
  expect_rel(predict(c).at("stop_time").value, 0.33539080845354, hand_rel);
  c.coulomb_load = CoulombLoad::net;
  expect_rel(predict(c).at("distance").value, 2.5484198777, hand_rel);
}

TEST(Predict, Rolling) {
  Material m = paper_material(0.0, 0.3);
  m.rolling_friction = 0.2;
  const Case c = make_case(TestKind{"rolling"}, NormalModel::hertz, m,
                           {sphere("ball", Vec3(0, 0, 0.5), Vec3(1, 0, 0)), plate()}, down);
  const auto p = predict(c);
  ASSERT_EQ(p.size(), 6u);  // five closed forms and the zero torque spread
  expect_rel(p.at("slip_end_time").value, 0.18533963488, hand_rel);
  expect_rel(p.at("slip_end_speed").value, 5.0 / 11.0, 1e-12);
  // To v_s = 1e-3 m/s at a = 0.981 / 0.7 = 1.4014286 m/s^2 (physics.md eq. (82a)):
  // 0.50968399592 - 1e-3 / a = 0.50897043833 s; 0.20850708924 - 1e-6 / (2 a) = 0.20850673246 m
  expect_rel(p.at("stop_time").value, 0.50897043833, hand_rel);
  expect_rel(p.at("stop_distance").value, 0.20850673246, hand_rel);
  expect_rel(p.at("rolling_torque_mean").value, 0.981, 1e-15);  // 0.2 * 0.5 * 1 * 9.81
}

TEST(Predict, SpinningHertzAndHooke) {
  Material m = paper_material(0.0, 0.3);
  m.spinning_friction = 0.2;
  BodySpec ball = sphere("ball", Vec3(0, 0, 0.5));
  ball.angular_velocity = Vec3(0, 0, 1);
  Case c = make_case(TestKind{"spinning"}, NormalModel::hertz, m, {ball, plate()}, down);
  auto p = predict(c);
  expect_rel(p.at("static_overlap").value, 1.127797432e-3, hand_rel);
  expect_rel(p.at("spin_torque_mean").value, 0.06585208309, hand_rel);
  // To w_s = 1e-3 rad/s (physics.md eq. (85a)): 1.51855484759 * 0.999 = 1.51703629274 s
  expect_rel(p.at("spin_stop_time").value, 1.51703629274, hand_rel);
  c.model = NormalModel::hooke;  // v_c = 1 m/s (Case default)
  p = predict(c);
  expect_rel(p.at("static_overlap").value, 5.476954508e-4, hand_rel);
}

TEST(Predict, StackOrdersByHeight) {
  // Listed top first; the column is plate -> low -> high.
  const Case c = make_case(TestKind{"stack"}, NormalModel::hertz, paper_material(0.3, 0.3),
                           {sphere("high", Vec3(0, 0, 1.5)), plate(), sphere("low", Vec3(0, 0, 0.5))},
                           down);
  const auto p = predict(c);
  ASSERT_EQ(p.size(), 5u);
  // plate-low: R = 0.5, load 2 * 9.81: (19.62 / 259013.47)^(2/3) = 1.7902668e-3
  expect_rel(p.at("overlap_plate_low").value, 1.7902668305e-3, hand_rel);
  // low-high: R = 0.25, k_n = 4/3 * 274725.27 * 0.5 = 183150.18; (9.81 / 183150.18)^(2/3)
  //   = 1.4209357e-3
  expect_rel(p.at("overlap_low_high").value, 1.4209357250e-3, hand_rel);
  EXPECT_EQ(p.at("lateral_drift_max").value, 0.0);
  EXPECT_EQ(p.at("spin_max").value, 0.0);
  // At rest: without an expected value the scenario's max_speed_end tolerance held nothing.
  EXPECT_EQ(p.at("max_speed_end").value, 0.0);
}

TEST(Predict, CohesionHoldsSeparatesKnifeEdge) {
  Material m = paper_material(0.0, 0.3);
  m.cohesion.model = CohesionModel::constant;
  m.cohesion.constant_force = 10.0;
  BodySpec upper = sphere("upper", Vec3(0, 0, 1.0));
  upper.motion = Motion::fixed;
  const BodySpec lower = sphere("lower", Vec3(0, 0, 0.0));
  Case c = make_case(TestKind{"cohesion"}, NormalModel::hertz, m, {upper, lower}, Vec3(0, 0, -8.0));
  auto p = predict(c);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p.at("held").value, 1.0);
  EXPECT_DOUBLE_EQ(p.at("bond_number").value, 1.25);  // Bo = 10 / (1 * 8)
  EXPECT_DOUBLE_EQ(p.at("settled_elastic_force").value, 2.0);  // 10 - 8
  EXPECT_DOUBLE_EQ(p.at("settled_net_force").value, -8.0);
  c.gravity = Vec3(0, 0, -10.0);
  p = predict(c);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(std::isnan(p.at("held").value));
  EXPECT_NE(p.at("held").note.find("knife edge"), std::string::npos);
  c.gravity = Vec3(0, 0, -12.0);
  p = predict(c);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.at("held").value, 0.0);
}

TEST(Predict, MissingPlateThrows) {
  const Case c = make_case(TestKind{"sliding"}, NormalModel::hooke, paper_material(0.0, 0.5),
                           {sphere("ball", Vec3(0, 0, 0.5), Vec3(1, 0, 0))}, down);
  EXPECT_THROW(predict(c), std::invalid_argument);
}

}  // namespace
}  // namespace demcheck::kinds
