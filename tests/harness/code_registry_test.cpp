// The registry of codes: each declares what it can express (an allow-list), and a case that uses
// anything else is unavailable with the reason and never reaches the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include "demcheck/core/capabilities.h"
#include "harness/run/code_registry.h"
#include "harness/compare/compare.h"
#include "harness/run/matrix.h"

namespace demcheck {
namespace {

Case two_spheres() {
  Case c;
  c.test = "normal_impact";
  c.kind = TestKind{"normal_impact"};
  c.label = "e=0.5";
  c.model = NormalModel::hertz;
  c.duration = 1e-3;
  Material bead;
  bead.young = 0.5e6;
  bead.poisson = 0.3;
  bead.restitution = 0.5;
  c.materials["bead"] = bead;
  BodySpec a, b;
  a.name = "a";
  b.name = "b";
  a.material = b.material = "bead";
  a.radius = b.radius = 0.5;
  a.mass = b.mass = 1.0;
  b.position = Vec3(1.2, 0, 0);
  c.bodies = {a, b};
  return c;
}

bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

TEST(Capabilities, CaseFeaturesNameEveryChoice) {
  Case c = two_spheres();
  c.materials["bead"].cohesion.model = CohesionModel::perko;
  c.materials["bead"].rolling_friction = 0.1;
  const std::vector<std::string> f = case_features(c);
  for (const char* expected : {"kind:normal_impact", "normal:hertz", "tangential:multistep", "coulomb_reset:spring",
                               "shape:sphere", "motion:free", "cohesion:perko", "rolling_friction"})
    EXPECT_TRUE(has(f, expected)) << expected;
  EXPECT_FALSE(has(f, "spinning_friction"));
  EXPECT_FALSE(has(f, "plates:many"));
  EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
}

TEST(Capabilities, AnUndeclaredFeatureIsNamedWithItsReason) {
  Capabilities declared;
  declared.features = case_features(two_spheres());
  EXPECT_EQ(undeclared_features("x", declared, two_spheres()), "");
  Case cohesive = two_spheres();
  cohesive.materials["bead"].cohesion.model = CohesionModel::dmt;
  EXPECT_EQ(undeclared_features("x", declared, cohesive), "x does not declare cohesion:dmt, coulomb_load:repulsive (not mapped by its adapter)");
  declared.reasons["cohesion:dmt"] = "x has no DMT law";
  EXPECT_EQ(undeclared_features("x", declared, cohesive), "x does not declare cohesion:dmt, coulomb_load:repulsive: x has no DMT law");
}

TEST(CodeRegistry, EveryLiveCodeDeclaresWhatItExpresses) {
  const std::vector<ReferenceCode> live = reference_codes();
  ASSERT_FALSE(live.empty());
  for (const ReferenceCode& code : live) {
    EXPECT_FALSE(code.capabilities.features.empty()) << code.name;
    EXPECT_TRUE(code.missing) << code.name;
    EXPECT_TRUE(code.version) << code.name;
  }
  for (const ReferenceCode& code : recorded_codes()) EXPECT_FALSE(code.run_group) << code.name;
  EXPECT_NE(code_names().find("chrono-recorded"), std::string::npos);
  EXPECT_EQ(code_names(true).find("chrono-recorded"), std::string::npos);
}

// Fails closed: no live code declares Perko cohesion with a Hertz pair of spheres... except one
// that says so; every other code must answer unavailable, naming the feature.
TEST(CodeRegistry, ACaseWithAnUndeclaredLawIsUnavailableAndNeverRun) {
  Case c = two_spheres();
  c.materials["bead"].cohesion.model = CohesionModel::perko;
  for (const ReferenceCode& code : reference_codes()) {
    if (has(code.capabilities.features, "cohesion:perko")) continue;
    EXPECT_NE(undeclared_features(code.name, code.capabilities, c).find("cohesion:perko"), std::string::npos)
        << code.name;
  }
  // A code whose adapter would run anything: the registry's gate alone keeps the case from it.
  std::atomic<int> calls{0};
  ReferenceCode permissive;
  permissive.name = "permissive";
  permissive.capabilities.features = case_features(two_spheres());
  permissive.run_group = [&calls](const std::vector<Case>& group, const ReferenceContext&) {
    calls += static_cast<int>(group.size());
    return std::vector<RunOutput>(group.size());
  };
  Scenario s;
  s.test = c.test;
  s.kind = c.kind;
  s.cases = {c, two_spheres()};
  ReferenceContext context;
  context.work_dir = ::testing::TempDir();
  const CodeResults out = run_reference(s, permissive, context);
  ASSERT_EQ(out.results.size(), 2u);
  EXPECT_EQ(out.results[0].run.status, "unavailable");
  EXPECT_NE(out.results[0].run.log.find("cohesion:perko"), std::string::npos);
  EXPECT_EQ(out.results[1].run.status, "ok");
  EXPECT_EQ(calls.load(), 1);
}

}  // namespace
}  // namespace demcheck
