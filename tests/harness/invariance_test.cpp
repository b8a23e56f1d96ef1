// The invariance transformations of a scene (harness/run/invariance.h) and the rows that hold a
// transformed run to the untransformed one (harness/compare/invariance.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "harness/compare/invariance.h"
#include "harness/run/invariance.h"
#include "harness/run/matrix.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"
#include "support/scratch.h"

namespace demcheck::invariance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BodySpec body(const std::string& name, Shape shape, Motion motion, double radius, double mass) {
  BodySpec b;
  b.name = name;
  b.shape = shape;
  b.motion = motion;
  b.material = "bead";
  b.radius = radius;
  b.mass = mass;
  return b;
}

// A tilted plate under gravity, with a free and a fixed sphere above it: every vector of
// a scene set to something without symmetry.
Case scene() {
  Case c;
  c.test = "t";
  c.label = "a";
  c.kind = TestKind{"normal_impact"};
  c.duration = 0.5;
  c.gravity = Vec3(0.1, -0.2, -9.8);
  BodySpec plate = body("plate", Shape::plate, Motion::fixed, 0.0, 0.0);
  plate.position = Vec3(0.0, 0.0, -1.0);
  plate.normal = Vec3(0.1, 0.2, 1.0).normalized();
  BodySpec ball = body("ball", Shape::sphere, Motion::free, 0.5, 1.0);
  ball.position = Vec3(1.0, 2.0, 3.0);
  ball.velocity = Vec3(0.5, -1.5, 2.5);
  ball.angular_velocity = Vec3(-3.0, 4.0, 5.0);
  BodySpec base = body("base", Shape::sphere, Motion::fixed, 0.25, 2.0);
  base.position = Vec3(-1.0, 0.5, 0.25);
  c.bodies = {plate, ball, base};
  return c;
}

Case with_box(Case c) {
  BodySpec box = body("box", Shape::box, Motion::free, 0.0, 1.0);
  box.half_extents = Vec3(0.1, 0.2, 0.3);
  box.position = Vec3(2.0, 0.0, 0.0);
  c.bodies.push_back(box);
  return c;
}

TEST(InvarianceTransform, SwapReversesTheBodiesAndNothingElse) {
  const Case c = scene();
  const Transformed t = transform_case(c, Transform::swap);
  ASSERT_TRUE(t.unavailable.empty());
  ASSERT_EQ(t.c.bodies.size(), 3u);
  EXPECT_EQ(t.c.bodies[0].name, "base");
  EXPECT_EQ(t.c.bodies[1].name, "ball");
  EXPECT_EQ(t.c.bodies[2].name, "plate");
  EXPECT_EQ(t.c.bodies[1].position, c.bodies[1].position);
  EXPECT_EQ(t.c.gravity, c.gravity);
}

TEST(InvarianceTransform, PermutationIsTheCyclicAxisPermutationExactly) {
  const Mat3 p = permutation_matrix();
  EXPECT_EQ(Vec3(p * Vec3::UnitX()), Vec3(Vec3::UnitY()));
  EXPECT_EQ(Vec3(p * Vec3::UnitY()), Vec3(Vec3::UnitZ()));
  EXPECT_EQ(Vec3(p * Vec3::UnitZ()), Vec3(Vec3::UnitX()));
  EXPECT_DOUBLE_EQ(p.determinant(), 1.0);  // proper: no mirror
  const Case c = with_box(scene());
  const Transformed t = transform_case(c, Transform::permutation);
  ASSERT_TRUE(t.unavailable.empty()) << t.unavailable;
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    EXPECT_EQ(t.c.bodies[b].position, Vec3(p * c.bodies[b].position));  // the same numbers, in other slots
    EXPECT_EQ(t.c.bodies[b].velocity, Vec3(p * c.bodies[b].velocity));
    EXPECT_EQ(t.c.bodies[b].angular_velocity, Vec3(p * c.bodies[b].angular_velocity));
    EXPECT_EQ(t.c.bodies[b].normal, Vec3(p * c.bodies[b].normal));
  }
  EXPECT_EQ(t.c.bodies[3].half_extents, Vec3(0.3, 0.1, 0.2));
  EXPECT_EQ(t.c.gravity, Vec3(p * c.gravity));
}

TEST(InvarianceTransform, RotationIsProperAndAlongNoAxis) {
  const Mat3 r = rotation_matrix();
  EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  EXPECT_NEAR(std::acos((r.trace() - 1.0) / 2.0) * 180.0 / 3.14159265358979323846, kRotationDegrees, 1e-12);
  for (const Vec3& axis : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ())})
    EXPECT_LT(std::abs((r * axis).dot(axis)), 1.0 - 1e-3) << "an axis left (nearly) in place";
  const Case c = scene();
  const Transformed t = transform_case(c, Transform::rotation);
  ASSERT_TRUE(t.unavailable.empty());
  // Lengths and the angles between the scene's vectors are kept, up to round-off.
  EXPECT_NEAR(t.c.gravity.dot(t.c.bodies[0].normal), c.gravity.dot(c.bodies[0].normal), 1e-14);
  EXPECT_NEAR((t.c.bodies[1].position - t.c.bodies[2].position).norm(),
              (c.bodies[1].position - c.bodies[2].position).norm(), 1e-14);
  EXPECT_NEAR(t.c.bodies[1].velocity.dot(t.c.bodies[1].angular_velocity),
              c.bodies[1].velocity.dot(c.bodies[1].angular_velocity), 1e-13);
  EXPECT_LT((t.c.bodies[1].velocity - Vec3(r * c.bodies[1].velocity)).norm(), 1e-15);
}

TEST(InvarianceTransform, RotationOfABoxIsUnavailable) {
  const Transformed t = transform_case(with_box(scene()), Transform::rotation);
  EXPECT_NE(t.unavailable.find("'box' is a box"), std::string::npos) << t.unavailable;
}

TEST(InvarianceTransform, BoostMovesEveryBodyAndPrescribesTheFixedOnes) {
  Case c = scene();
  c.bodies.erase(c.bodies.begin());  // no plate
  const Transformed t = transform_case(c, Transform::boost);
  ASSERT_TRUE(t.unavailable.empty()) << t.unavailable;
  EXPECT_EQ(t.c.bodies[0].velocity, c.bodies[0].velocity + kBoost);
  EXPECT_EQ(t.c.bodies[0].motion, Motion::free);
  EXPECT_EQ(t.c.bodies[1].velocity, kBoost);
  EXPECT_EQ(t.c.bodies[1].motion, Motion::prescribed);
  EXPECT_EQ(t.c.bodies[1].angular_velocity, c.bodies[1].angular_velocity);
  EXPECT_EQ(t.c.bodies[0].position, c.bodies[0].position);
}

TEST(InvarianceTransform, BoostWithAPlateOrASettlePhaseIsUnavailable) {
  EXPECT_NE(transform_case(scene(), Transform::boost).unavailable.find("'plate' is a plate"), std::string::npos);
  Case c = scene();
  c.bodies.erase(c.bodies.begin());
  c.settle_time = 0.5;
  EXPECT_NE(transform_case(c, Transform::boost).unavailable.find("settle"), std::string::npos);
}

TEST(InvarianceTransform, ScenariosKeepTheTwoBodyCasesAndListTheOnesThatCannotBeTransformed) {
  Scenario s;
  s.test = "t";
  Case bed = scene();
  bed.container = true;
  s.cases = {scene(), with_box(scene()), bed};
  const TransformedScenarios t = transform_scenarios({s}, Transform::rotation);
  ASSERT_EQ(t.scenarios.size(), 1u);
  ASSERT_EQ(t.scenarios[0].cases.size(), 1u);
  EXPECT_EQ(t.index[0], std::vector<std::size_t>{0});
  ASSERT_EQ(t.unavailable[0].size(), 1u);  // the box; the bed is not a two-body case
  EXPECT_EQ(t.unavailable[0][0].first, 1u);
}

TEST(InvarianceRow, RelativeToleranceAndAbsoluteFloor) {
  const Case c = scene();  // L = 0.5 m
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::swap, "max_overlap", 1.0 + 5e-10, 1.0).status, "pass");
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::swap, "max_overlap", 1.0 + 2e-9, 1.0).status, "fail");
  // A length that vanishes: within 1e-9 x 0.5 m of 0 passes, beyond fails.
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::rotation, "max_overlap", 4e-10, 0.0).status, "pass");
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::rotation, "max_overlap", 6e-10, 0.0).status, "fail");
  // A ratio's scale is 1.
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::rotation, "e_out", 9e-10, 0.0).status, "pass");
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::rotation, "e_out", 1.1e-9, 0.0).status, "fail");
  // A metric of no declared dimension has no floor.
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::rotation, "unheard_of", 1e-300, 0.0).status, "fail");
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::boost, "e_out", kNaN, kNaN).status, "pass");
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::boost, "e_out", kNaN, 0.5).status, "fail");
  EXPECT_EQ(invariance_row(c, "a", "solver", "", Transform::boost, "e_out", 0.5, kNaN).status, "fail");
  const Row row = invariance_row(c, "a", "lammps", "naive", Transform::permutation, "e_out", 0.5, 0.5);
  EXPECT_EQ(row.reference, "invariance/permutation");
  EXPECT_EQ(row.variant, "naive");
  EXPECT_EQ(row.tol_kind, "rel");
  EXPECT_DOUBLE_EQ(row.tol, kRelativeTolerance);
}

TEST(InvarianceRow, ScalesFromTheCasePhysics) {
  const Case c = scene();
  EXPECT_DOUBLE_EQ(metric_scale(c, "max_overlap").value, 0.5);
  EXPECT_DOUBLE_EQ(metric_scale(c, "contact_time").value, 0.5);  // the duration
  EXPECT_DOUBLE_EQ(metric_scale(c, "e_out").value, 1.0);
  EXPECT_EQ(metric_scale(c, "unheard_of").value, 0.0);
}

// Two spheres meeting head on through the solver: every transformation keeps every observable. The
// gap is 5.026 mm, not the file's 5 mm: 5 mm closes at 2 m/s in exactly 125 steps of 2e-5 s, so the
// step at which the contact begins is decided by round-off, which differs between frames (the
// rotated and the boosted runs then differ by 1e-6 in e').
TEST(InvarianceRows, HeadOnImpactThroughTheSolverIsInvariant) {
  const Scenario s = parse_scenario(test::ScenarioText(test::kSpheresHeadOn)
                                        .set("bodies.left.position", "[0, 0, -0.502513]")
                                        .set("bodies.right.position", "[0, 0, 0.502513]")
                                        .str(),
                                    "head_on.toml");
  MatrixOptions options;
  options.solver_only = true;
  options.work_dir = test::scratch_dir("invariance", "rows").string();
  const std::vector<std::vector<CodeResults>> matrix = run_matrix({s}, options);
  const std::vector<InvarianceRun> runs = run_invariance({s}, options);
  ASSERT_EQ(runs.size(), std::size(kTransforms));
  for (const InvarianceRun& run : runs) {
    const std::vector<Row> rows = invariance_rows({s}, matrix, run);
    ASSERT_EQ(rows.size(), 4u) << to_string(run.cases.transform);  // e_out, max_overlap, contact_time, peak_normal_force
    for (const Row& r : rows) {
      EXPECT_EQ(r.status, "pass") << r.reference << " " << r.metric << " " << r.value << " " << r.expected;
      EXPECT_EQ(r.reference, reference_of(run.cases.transform));
    }
  }
}

// The same impact from the file's 5 mm gap, which closes on a step boundary: the swap and the
// permutation keep the arithmetic (and pass); the rotation and the boost change the round-off of the
// positions, which moves the onset by a step, and their rows say so (a change of 1e-6 in e').
TEST(InvarianceRows, ContactBeginningOnAStepBoundaryIsCaughtByTheRotation) {
  const Scenario s = parse_scenario(std::string(test::kSpheresHeadOn), "head_on.toml");
  MatrixOptions options;
  options.solver_only = true;
  options.work_dir = test::scratch_dir("invariance", "boundary").string();
  const std::vector<std::vector<CodeResults>> matrix = run_matrix({s}, options);
  for (const InvarianceRun& run : run_invariance({s}, options)) {
    bool any_fail = false;
    for (const Row& r : invariance_rows({s}, matrix, run)) any_fail = any_fail || r.status == "fail";
    EXPECT_EQ(any_fail, run.cases.transform == Transform::rotation || run.cases.transform == Transform::boost)
        << to_string(run.cases.transform);
  }
}

}  // namespace
}  // namespace demcheck::invariance
