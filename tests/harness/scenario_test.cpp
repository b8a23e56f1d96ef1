// Scenario files: a full valid file parses into the expected cases, and every class of bad input is
// reported as "FILE:LINE: KEY: what was expected".
#include "support/scenario_errors.h"
#include "harness/scenario/scenario.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "support/paths.h"
#include "support/files.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

const std::string kDataDir = test::test_data_dir();
const std::string kFullExample = kDataDir + "/scenarios/full.toml";

using test::ScenarioText;

// The smallest valid file (its line numbers: support/scenarios.h).
constexpr std::string_view kMinimal = test::kSphereOnPlate;

// kMinimal (or `text`) with one exact text replaced (the text must occur exactly once).
std::string edited(std::string_view from, std::string_view to, std::string_view text = kMinimal) {
  return ScenarioText(text).replace(from, to).str();
}

std::string with_appended(std::string_view extra) { return ScenarioText(kMinimal).append(extra).str(); }

using test::error_of;

using test::read_text;

double tan_deg(double deg) { return std::tan(deg * std::numbers::pi / 180.0); }

// ---------------------------------------------------------------- valid files

TEST(ScenarioFull, ScenarioFields) {
  const Scenario s = load_scenario(kFullExample);
  EXPECT_EQ(s.source_file, kFullExample);
  EXPECT_EQ(s.test, "oblique_impact");
  EXPECT_EQ(s.kind, TestKind{"oblique_impact"});
  EXPECT_EQ(s.description, "Sphere hits a plate at an angle; all three models.");
  // 2..88 step 1 (87 values) and 60..66 step 0.1 (61 values) share 60, 61, ..., 66 (7 values).
  EXPECT_EQ(s.cases.size(), 3u * 141u);
}

TEST(ScenarioFull, CasesAreModelMajor) {
  const Scenario s = load_scenario(kFullExample);
  ASSERT_EQ(s.cases.size(), 423u);
  const NormalModel order[] = {NormalModel::hooke, NormalModel::hertz, NormalModel::flores};
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    EXPECT_EQ(s.cases[k].model, order[k / 141]) << k;
    EXPECT_EQ(s.cases[k].sweep_value, s.cases[k % 141].sweep_value) << k;
  }
  EXPECT_EQ(s.cases[0].label, "phi=2.0");
  EXPECT_EQ(s.cases[140].label, "phi=88.0");
  EXPECT_EQ(s.cases[141].label, "phi=2.0");
  EXPECT_EQ(s.cases[141].model, NormalModel::hertz);
}

TEST(ScenarioFull, RangesUnionIsSortedWithoutDuplicates) {
  const Scenario s = load_scenario(kFullExample);
  ASSERT_GE(s.cases.size(), 141u);
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < 141; ++k) {
    const Case& c = s.cases[k];
    EXPECT_EQ(c.sweep_name, "phi");
    if (k > 0) {
      EXPECT_GT(c.sweep_value, s.cases[k - 1].sweep_value + 1e-9) << k;
    }
    labels.push_back(c.label);
  }
  EXPECT_EQ(s.cases[0].sweep_value, 2.0);
  EXPECT_EQ(s.cases[140].sweep_value, 88.0);
  // 2..59 come from the first range alone; 60.0 is then followed by the 0.1 steps.
  EXPECT_EQ(labels[57], "phi=59.0");
  EXPECT_EQ(labels[58], "phi=60.0");
  EXPECT_EQ(labels[59], "phi=60.1");
  EXPECT_EQ(labels[58 + 45], "phi=64.5");
  EXPECT_EQ(s.cases[58 + 45].sweep_value, 60.0 + 45 * 0.1);  // from + k * step, not accumulated
  EXPECT_EQ(labels[58 + 60], "phi=66.0");
  EXPECT_EQ(labels[58 + 61], "phi=67.0");
}

TEST(ScenarioFull, RunGravityObserve) {
  const Case c = load_scenario(kFullExample).cases.at(0);
  EXPECT_EQ(c.source_file, kFullExample);
  EXPECT_EQ(c.test, "oblique_impact");
  EXPECT_EQ(c.kind, TestKind{"oblique_impact"});
  EXPECT_EQ(c.tangential, TangentialMode::onestep);
  EXPECT_EQ(c.coulomb_reset, CoulombReset::spring_and_dashpot);
  EXPECT_TRUE(c.no_tension);
  EXPECT_EQ(c.characteristic_velocity, 2.0);
  EXPECT_EQ(c.dt, 1e-5);
  EXPECT_EQ(c.duration, 0.05);
  EXPECT_EQ(c.settle_time, 0.2);
  EXPECT_EQ(c.record_every, 10);
  // magnitude 9.81 along [0, 0, -2] normalised.
  EXPECT_EQ(c.gravity, Vec3(0.0, 0.0, -9.81));
  EXPECT_EQ(c.gravity_start, 0.01);
  EXPECT_EQ(c.observe.stop_speed, 2e-3);
  EXPECT_EQ(c.observe.stop_spin, 3e-3);
  EXPECT_EQ(c.observe.window_start, 0.02);
  EXPECT_EQ(c.observe.roll_tolerance, 4e-3);
  EXPECT_EQ(c.observe.saturation_tolerance, 5e-3);
}

TEST(ScenarioFull, Materials) {
  const Case c = load_scenario(kFullExample).cases.at(0);
  ASSERT_EQ(c.materials.size(), 2u);
  const Material& bead = c.materials.at("bead");
  EXPECT_EQ(bead.name, "bead");
  EXPECT_EQ(bead.young, 0.5e6);
  EXPECT_EQ(bead.poisson, 0.3);
  EXPECT_EQ(bead.restitution, 1.0);
  EXPECT_EQ(bead.friction, 0.3);
  EXPECT_EQ(bead.rolling_friction, 0.2);
  EXPECT_EQ(bead.spinning_friction, 0.1);
  EXPECT_EQ(bead.cohesion.model, CohesionModel::constant);
  EXPECT_EQ(bead.cohesion.constant_force, 10.0);
  const Material& wall = c.materials.at("wall");
  EXPECT_EQ(wall.young, 1e9);
  EXPECT_EQ(wall.friction, 0.0);
  EXPECT_EQ(wall.cohesion.model, CohesionModel::none);
}

TEST(ScenarioFull, BodiesInFileOrder) {
  const Case c = load_scenario(kFullExample).cases.at(0);
  ASSERT_EQ(c.bodies.size(), 3u);
  EXPECT_EQ(c.bodies[0].name, "top");
  EXPECT_EQ(c.bodies[1].name, "box");
  EXPECT_EQ(c.bodies[2].name, "floor");

  const BodySpec& top = c.bodies[0];
  EXPECT_EQ(top.shape, Shape::sphere);
  EXPECT_EQ(top.motion, Motion::free);
  EXPECT_EQ(top.material, "bead");
  EXPECT_EQ(top.radius, 0.5);
  EXPECT_EQ(top.mass, 1.0);
  EXPECT_EQ(top.position, Vec3(0, 0, 0.5));
  EXPECT_EQ(top.angular_velocity, Vec3(0, 0, 1));

  const BodySpec& box = c.bodies[1];
  EXPECT_EQ(box.shape, Shape::box);
  EXPECT_EQ(box.motion, Motion::prescribed);
  EXPECT_EQ(box.half_extents, Vec3(0.5, 0.25, 0.125));
  EXPECT_EQ(box.corner_radius, 0.05);
  EXPECT_EQ(box.mass, 2.0);
  EXPECT_EQ(box.velocity, Vec3(5, 0, 0));

  const BodySpec& floor = c.bodies[2];
  EXPECT_EQ(floor.shape, Shape::plate);
  EXPECT_EQ(floor.motion, Motion::fixed);  // the default for a plate
  EXPECT_EQ(floor.material, "wall");
  EXPECT_EQ(floor.normal, Vec3(0, 0, 1));  // [0, 0, 2] normalised
}

TEST(ScenarioFull, ImpactVelocityFollowsTheSweptAngle) {
  const Scenario s = load_scenario(kFullExample);
  int checked = 0;
  for (const Case& c : s.cases) {
    if (c.label != "phi=30.0" && c.label != "phi=64.5") continue;
    const Vec3 v = c.bodies.at(0).velocity;
    EXPECT_NEAR(v.x(), tan_deg(c.sweep_value), 1e-15) << c.label;
    EXPECT_EQ(v.y(), 0.0);
    EXPECT_EQ(v.z(), -1.0);
    ++checked;
  }
  EXPECT_EQ(checked, 6);  // two angles x three models
}

TEST(ScenarioFull, TolerancesAndNotes) {
  const Scenario s = load_scenario(kFullExample);
  ASSERT_EQ(s.tolerances.size(), 2u);
  // File order, not alphabetical.
  EXPECT_EQ(s.tolerances[0].metric, "omega_out");
  EXPECT_EQ(s.tolerances[0].kind, "rel");
  EXPECT_EQ(s.tolerances[0].value, 1e-3);
  EXPECT_TRUE(s.tolerances[0].models.empty());
  EXPECT_EQ(s.tolerances[0].why, "physics.md sec. 7.4");
  EXPECT_EQ(s.tolerances[1].metric, "e_t");
  EXPECT_EQ(s.tolerances[1].kind, "abs");
  EXPECT_EQ(s.tolerances[1].value, 2e-3);
  EXPECT_EQ(s.tolerances[1].models, (std::vector<std::string>{"hooke", "hertz"}));
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes.at("onset_angle"),
            "A compliant tangential spring reaches full sliding before 64.54 deg.");
}

TEST(ScenarioMinimal, DefaultsApplied) {
  const Scenario s = parse_scenario(kMinimal, "min.toml");
  EXPECT_EQ(s.kind, TestKind{"normal_impact"});  // kind defaults to the name
  EXPECT_EQ(s.description, "");
  EXPECT_TRUE(s.tolerances.empty());
  EXPECT_TRUE(s.notes.empty());
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].model, NormalModel::hooke);
  EXPECT_EQ(s.cases[1].model, NormalModel::hertz);
  const Case& c = s.cases[0];
  EXPECT_EQ(c.source_file, "min.toml");
  EXPECT_EQ(c.label, "base");
  EXPECT_EQ(c.sweep_name, "");
  EXPECT_EQ(c.tangential, TangentialMode::multistep);
  EXPECT_EQ(c.coulomb_reset, CoulombReset::spring);
  EXPECT_FALSE(c.no_tension);
  EXPECT_EQ(c.coulomb_load, CoulombLoad::repulsive);
  EXPECT_EQ(c.flores_impact_speed, FloresImpactSpeed::approach);
  EXPECT_EQ(c.flores_rest_speed, 0.01);  // 0.01 v_c
  EXPECT_EQ(c.characteristic_velocity, 1.0);
  EXPECT_EQ(c.settle_time, 0.0);
  EXPECT_EQ(c.record_every, 1);
  EXPECT_EQ(c.gravity, Vec3::Zero());
  EXPECT_EQ(c.gravity_start, 0.0);
  EXPECT_EQ(c.observe.stop_speed, 1e-3);
  EXPECT_EQ(c.observe.stop_spin, 1e-3);
  EXPECT_EQ(c.observe.window_start, 0.0);
  EXPECT_EQ(c.observe.roll_tolerance, 1e-3);
  EXPECT_EQ(c.observe.saturation_tolerance, 1e-3);
  const Material& bead = c.materials.at("bead");
  EXPECT_EQ(bead.friction, 0.0);
  EXPECT_EQ(bead.rolling_friction, 0.0);
  EXPECT_EQ(bead.spinning_friction, 0.0);
  EXPECT_EQ(bead.cohesion.model, CohesionModel::none);
  ASSERT_EQ(c.bodies.size(), 2u);
  EXPECT_EQ(c.bodies[0].motion, Motion::free);
  EXPECT_EQ(c.bodies[0].angular_velocity, Vec3::Zero());
  EXPECT_FALSE(c.bodies[0].lock_rotation);
  EXPECT_EQ(c.bodies[1].motion, Motion::fixed);
}

TEST(ScenarioMinimal, ContactRulesOfTheRun) {
  const Case c = parse_scenario(edited("dt = 1e-5", "dt = 1e-5\ncharacteristic_velocity = 2.0\n"
                                                    "coulomb_load = \"net\"\nflores_impact_speed = \"floored_at_vc\""),
                                "x.toml")
                     .cases.at(0);
  EXPECT_EQ(c.coulomb_load, CoulombLoad::net);
  EXPECT_EQ(c.flores_impact_speed, FloresImpactSpeed::floored_at_vc);
  EXPECT_EQ(c.flores_rest_speed, 0.02);  // the default follows v_c
  const Case d = parse_scenario(edited("dt = 1e-5", "dt = 1e-5\nflores_rest_speed = 1e-4"), "x.toml").cases.at(0);
  EXPECT_EQ(d.flores_rest_speed, 1e-4);
}

TEST(ScenarioMinimal, RestOnAPlateAtEachModelsStaticOverlap) {
  const std::string text = edited("position = [0, 0, 0.6]\nvelocity = [0, 0, -1]", "position = [0.3, 0, 0.6]\nrest_on = \"floor\"") +
                           "[gravity]\nmagnitude = 9.81\n";
  const Scenario s = parse_scenario(text, "x.toml");
  // Hertz (physics.md eq. (64)): E* = 0.5 MPa / (2 (1 - 0.3^2)) = 274725.27 Pa, k_n = 4/3 E* sqrt(0.5 m),
  // delta = (9.81 N / k_n)^(2/3) = 1.12779743e-3 m: the centre at 0.5 m - delta above the plate.
  ASSERT_EQ(s.cases.at(1).model, NormalModel::hertz);
  EXPECT_NEAR(s.cases[1].bodies[0].position.z(), 0.49887220256764, 1e-12);
  EXPECT_EQ(s.cases[1].bodies[0].position.x(), 0.3);  // its place in the plate's plane kept
  // Hooke's k_n (eq. (14)) differs, and so does its start.
  EXPECT_GT(std::abs(s.cases[0].bodies[0].position.z() - s.cases[1].bodies[0].position.z()), 1e-5);
  EXPECT_EQ(error_of(edited("position = [0, 0, 0.6]\nvelocity = [0, 0, -1]", "position = [0, 0, 0.6]\nrest_on = \"ball\"")),
            "bad.toml:20: bodies.ball.rest_on: expected the name of a plate or of a fixed sphere other than 'ball', got \"ball\"");
  EXPECT_EQ(error_of(edited("position = [0, 0, 0.6]\nvelocity = [0, 0, -1]", "position = [0, 0, 0.6]\nrest_on = \"floor\"")),
            "bad.toml:20: bodies.ball.rest_on: expected gravity from the start that presses the body onto its partner "
            "(its weight sets the static overlap)");
}

TEST(ScenarioMinimal, LockedRotation) {
  const Scenario s = parse_scenario(edited("velocity = [0, 0, -1]", "velocity = [0, 0, -1]\nlock_rotation = true"), "x.toml");
  EXPECT_TRUE(s.cases.at(0).bodies.at(0).lock_rotation);
  EXPECT_EQ(error_of(edited("velocity = [0, 0, -1]",
                            "velocity = [0, 0, -1]\nlock_rotation = true\nangular_velocity = [0, 1, 0]")),
            "bad.toml:22: bodies.ball.angular_velocity: expected zero for a body with lock_rotation = true (it never "
            "turns), got [0, 1, 0]");
  EXPECT_EQ(error_of(edited("normal = [0, 0, 1]", "normal = [0, 0, 1]\nlock_rotation = true")),
            "bad.toml:27: bodies.floor.lock_rotation: not used by a plate (it takes normal); remove it");
}

TEST(ScenarioMinimal, CaseLabelKindAndGravityDefaults) {
  const std::string text = edited("name = \"normal_impact\"",
                                  "name = \"my_test\"\nkind = \"sliding\"\ncase = \"v0=5\"") +
                           "[gravity]\nmagnitude = 2\n";
  const Scenario s = parse_scenario(text, "x.toml");
  EXPECT_EQ(s.test, "my_test");
  EXPECT_EQ(s.kind, TestKind{"sliding"});
  EXPECT_EQ(s.cases.at(0).label, "v0=5");
  EXPECT_EQ(s.cases.at(0).gravity, Vec3(0, 0, -2));  // default direction [0, 0, -1]
}

TEST(ScenarioMinimal, BoxDefaultsAndSphereKeysRefused) {
  const std::string box = edited("shape = \"sphere\"\nmaterial = \"bead\"\nradius = 0.5",
                                 "shape = \"box\"\nmaterial = \"bead\"\nhalf_extents = [1, 2, 3]");
  const BodySpec b = parse_scenario(box, "x.toml").cases.at(0).bodies.at(0);
  EXPECT_EQ(b.shape, Shape::box);
  EXPECT_EQ(b.half_extents, Vec3(1, 2, 3));
  EXPECT_EQ(b.corner_radius, 0.1);
  EXPECT_EQ(b.mass, 1.0);
  EXPECT_EQ(error_of(edited("half_extents = [1, 2, 3]", "half_extents = [1, 2, 3]\nradius = 1", box)),
            "bad.toml:18: bodies.ball.radius: not used by a box (it takes half_extents, corner_radius, "
            "mass, lock_rotation); remove it");
}

TEST(ScenarioMinimal, IntegerAcceptedAsNumber) {
  const Scenario s = parse_scenario(edited("radius = 0.5", "radius = 1"), "x.toml");
  EXPECT_EQ(s.cases.at(0).bodies.at(0).radius, 1.0);
}

TEST(ScenarioCohesion, DmtAndPerko) {
  const std::string dmt = with_appended("[materials.bead.cohesion]\nmodel = \"dmt\"\ncoefficient = 2.5\n");
  const Cohesion a = parse_scenario(dmt, "x.toml").cases.at(0).materials.at("bead").cohesion;
  EXPECT_EQ(a.model, CohesionModel::dmt);
  EXPECT_EQ(a.dmt_coefficient, 2.5);
  const std::string perko = with_appended(
      "[materials.bead.cohesion]\nmodel = \"perko\"\nhamaker = 4.3e-20\ncleanliness = 0.88\n"
      "separation = 1.5e-10\n");
  const Cohesion b = parse_scenario(perko, "x.toml").cases.at(0).materials.at("bead").cohesion;
  EXPECT_EQ(b.model, CohesionModel::perko);
  EXPECT_EQ(b.hamaker, 4.3e-20);
  EXPECT_EQ(b.cleanliness, 0.88);
  EXPECT_EQ(b.separation, 1.5e-10);
}

TEST(ScenarioSweep, LinspaceHundredValuesWithExactEndpoints) {
  const std::string text = with_appended(
      "[sweep]\nname = \"e\"\ntarget = \"materials.bead.restitution\"\n"
      "linspace = { from = 0.0, to = 1.0, count = 100 }\n");
  const Scenario s = parse_scenario(text, "x.toml");
  ASSERT_EQ(s.cases.size(), 200u);
  EXPECT_EQ(s.cases[0].sweep_value, 0.0);
  EXPECT_EQ(s.cases[99].sweep_value, 1.0);
  EXPECT_EQ(s.cases[0].label, "e=0.00");
  EXPECT_EQ(s.cases[1].label, "e=0.01");  // 1/99
  EXPECT_EQ(s.cases[50].label, "e=0.51");  // 50/99
  EXPECT_EQ(s.cases[99].label, "e=1.00");
  EXPECT_EQ(s.cases[100].label, "e=0.00");
  EXPECT_EQ(s.cases[100].model, NormalModel::hertz);
  for (std::size_t k = 0; k < 100; ++k) {
    EXPECT_DOUBLE_EQ(s.cases[k].sweep_value, k / 99.0);
    // The value is written into the material: that is what the solver reads.
    EXPECT_EQ(s.cases[k].materials.at("bead").restitution, s.cases[k].sweep_value);
  }
}

TEST(ScenarioSweep, ValuesLinspaceAndRangesUnion) {
  const std::string text = with_appended(
      "[sweep]\nname = \"e\"\ntarget = \"materials.bead.restitution\"\ndigits = 3\n"
      "values = [0.9, 0.25, 0.5000000001]\n"
      "linspace = { from = 0.5, to = 1.0, count = 3 }\n"
      "ranges = [ { from = 0.0, to = 0.3, step = 0.1 } ]\n");
  const Scenario s = parse_scenario(text, "x.toml");
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < s.cases.size() / 2; ++k) labels.push_back(s.cases[k].label);
  // 0.5000000001 is within 1e-9 of linspace's 0.5; 0.3 = 0 + 3 * 0.1 is within step * 1e-9 of `to`.
  EXPECT_EQ(labels, (std::vector<std::string>{"e=0.000", "e=0.100", "e=0.200", "e=0.250", "e=0.300",
                                              "e=0.500", "e=0.750", "e=0.900", "e=1.000"}));
  EXPECT_EQ(s.cases[5].sweep_value, 0.5);
}

TEST(ScenarioSweep, IntegerKeysAndArrayElements) {
  // gravity.magnitude is written as an integer; 10.1 must still be accepted.
  const std::string gravity = with_appended(
      "[gravity]\nmagnitude = 8\n[sweep]\nname = \"g\"\ntarget = \"gravity.magnitude\"\n"
      "digits = 1\nvalues = [12, 8, 10.1]\n");
  const Scenario g = parse_scenario(gravity, "x.toml");
  ASSERT_EQ(g.cases.size(), 6u);
  EXPECT_EQ(g.cases[0].gravity, Vec3(0, 0, -8));
  EXPECT_EQ(g.cases[1].gravity, Vec3(0, 0, -10.1));
  EXPECT_EQ(g.cases[2].label, "g=12.0");

  // record_every takes integers only; integral sweep values stay integers.
  const std::string record = with_appended(
      "[sweep]\nname = \"n\"\ntarget = \"run.record_every\"\ndigits = 0\nvalues = [1, 5]\n");
  EXPECT_EQ(error_of(edited("dt = 1e-5", "dt = 1e-5\nrecord_every = 2", record)), "no error");
  const Scenario r = parse_scenario(edited("dt = 1e-5", "dt = 1e-5\nrecord_every = 2", record), "x.toml");
  EXPECT_EQ(r.cases.at(1).record_every, 5);
  EXPECT_EQ(r.cases.at(1).label, "n=5");

  // An array element; a value that rounds to -0.00 is labelled 0.00.
  const std::string height = with_appended(
      "[sweep]\nname = \"z\"\ntarget = \"bodies.ball.position[2]\"\nvalues = [0.6, -0.001]\n");
  const Scenario h = parse_scenario(height, "x.toml");
  EXPECT_EQ(h.cases.at(0).label, "z=0.00");
  EXPECT_EQ(h.cases.at(0).bodies.at(0).position, Vec3(0, 0, -0.001));
  EXPECT_EQ(h.cases.at(1).label, "z=0.60");
}

// The full example of docs/scenarios.md (the first ```toml block after "## A full example") is a
// valid file: the reference page cannot drift from the parser.
TEST(ScenarioDocs, FullExampleParses) {
  const std::string doc = read_text(kDataDir + "/../../docs/scenarios.md");
  const std::size_t heading = doc.find("## A full example");
  ASSERT_NE(heading, std::string::npos);
  const std::size_t start = doc.find("```toml\n", heading);
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = doc.find("```", start + 8);
  ASSERT_NE(end, std::string::npos);
  const Scenario s = parse_scenario(doc.substr(start + 8, end - start - 8), "docs/scenarios.md");
  EXPECT_EQ(s.test, "normal_impact");
  EXPECT_EQ(s.cases.size(), 300u);
  EXPECT_EQ(s.cases.front().label, "e=0.00");
  EXPECT_EQ(s.cases.back().label, "e=1.00");
}

// Every scenario shipped in harness/scenarios/ and its nightly/ folder is a valid file.
TEST(ScenarioShipped, AllParse) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::bundled_scenario_dir())) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW({
      const Scenario s = load_scenario(entry.path().string());
      EXPECT_FALSE(s.cases.empty());
    });
    ++files;
  }
  EXPECT_GT(files, 0);
}

// ---------------------------------------------------------------- bad input, one class at a time

// One bad input and the whole message it must give.
struct Bad {
  std::string text;
  std::string message;
};

void expect_errors(const std::vector<Bad>& cases) {
  for (const Bad& bad : cases) EXPECT_EQ(error_of(bad.text), bad.message);
}

// The sweep block appended to kMinimal starts at line 27.
std::string with_sweep(std::string_view body) {
  return with_appended("[sweep]\nname = \"e\"\ntarget = \"materials.bead.restitution\"\n" + std::string(body));
}

// Thresholds as fractions of the launch (physics.md eq. (85b)): the moving body's launch speed and
// spin set observe.stop_speed, stop_spin and roll_tolerance, so a slow low-gravity launch is stopped
// at the same fraction of its speed as the Earth test (a fixed 1e-3 m/s would be 10% of 0.01 m/s).
TEST(ScenarioObserve, RelativeThresholdsScaleWithTheLaunch) {
  const std::string text = edited("velocity = [0, 0, -1]", "velocity = [0.03, 0, -0.04]\nangular_velocity = [0, 0, 2e-3]") +
                           "[observe]\nstop_speed_relative = 1e-3\nstop_spin_relative = 0.5\nroll_tolerance_relative = 2e-3\n";
  const Case c = parse_scenario(text, "slow.toml").cases.front();
  EXPECT_DOUBLE_EQ(c.observe.stop_speed, 1e-3 * 0.05);
  EXPECT_DOUBLE_EQ(c.observe.stop_spin, 0.5 * 2e-3);
  EXPECT_DOUBLE_EQ(c.observe.roll_tolerance, 2e-3 * 0.05);
}

TEST(ScenarioObserve, RelativeThresholdsFollowASweptLaunch) {
  const std::string text = with_appended("[observe]\nstop_speed_relative = 0.1\n[sweep]\nname = \"v\"\n"
                                         "target = \"bodies.ball.velocity[2]\"\nvalues = [-1, -0.01]\n");
  const Scenario s = parse_scenario(text, "swept.toml");
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_DOUBLE_EQ(s.cases[0].observe.stop_speed, 0.1);
  EXPECT_DOUBLE_EQ(s.cases[1].observe.stop_speed, 0.001);
}

TEST(ScenarioErrors, RelativeThresholds) {
  expect_errors({
      {with_appended("[observe]\nstop_speed = 1e-3\nstop_speed_relative = 1e-3\n"),
       "bad.toml:29: observe.stop_speed_relative: expected either observe.stop_speed or "
       "observe.stop_speed_relative, not both"},
      {with_appended("[observe]\nstop_speed_relative = 1\n"),
       "bad.toml:28: observe.stop_speed_relative: expected a number in (0, 1), got 1"},
      {with_appended("[observe]\nstop_spin_relative = 1e-3\n"),
       "bad.toml:28: observe.stop_spin_relative: expected a moving body launched with a non-zero angular velocity "
       "(the scale of the fraction), but ball has none"},
  });
}

// physics.md eq. (90a): stop.kinetic_energy_relative is a fraction of the free spheres' M |g| r_mean.
TEST(ScenarioStop, RelativeKineticEnergyScalesWithGravity) {
  const std::string base = with_appended("[gravity]\nmagnitude = 1.62\n[stop]\nkinetic_energy_relative = 2e-10\n");
  const Case c = parse_scenario(base, "moon.toml").cases.front();
  EXPECT_TRUE(c.stop.enabled);
  EXPECT_DOUBLE_EQ(c.stop.kinetic_energy, 2e-10 * 1.0 * 1.62 * 0.5);
  expect_errors({
      {with_appended("[stop]\nkinetic_energy_relative = 2e-10\n"),
       "bad.toml:28: stop.kinetic_energy_relative: expected free spheres under gravity (the scale M |g| r_mean of "
       "the fraction is 0)"},
      {with_appended("[gravity]\nmagnitude = 1.62\n[stop]\nkinetic_energy = 1e-9\nkinetic_energy_relative = 2e-10\n"),
       "bad.toml:31: stop.kinetic_energy_relative: expected either stop.kinetic_energy or "
       "stop.kinetic_energy_relative, not both"},
  });
}

TEST(ScenarioErrors, TomlSyntax) {
  EXPECT_EQ(error_of(edited("radius = 0.5", "radius =")).rfind("bad.toml:17: TOML syntax error: ", 0), 0u)
      << error_of(edited("radius = 0.5", "radius ="));
  EXPECT_EQ(error_of(edited("[bodies.floor]", "[bodies.floor")).rfind("bad.toml:22: TOML syntax error: ", 0), 0u);
  // A key defined twice is a TOML error too.
  EXPECT_EQ(error_of(edited("mass = 1.0", "mass = 1.0\nmass = 2.0")).rfind("bad.toml:19: TOML syntax error: ", 0), 0u);
}

TEST(ScenarioErrors, UnknownKey) {
  expect_errors({
      {edited("radius = 0.5", "radus = 0.5"),
       "bad.toml:17: bodies.ball.radus: unknown key; expected one of shape, material, radius, mass, "
       "half_extents, corner_radius, position, normal, velocity, angular_velocity, motion, impact, lock_rotation, rest_on; did "
       "you mean radius?"},
      {with_appended("[gravityy]\nmagnitude = 1\n"),
       "bad.toml:27: gravityy: unknown key; expected one of test, run, gravity, materials, bodies, "
       "cloud, stop, observe, sweep, tolerances, cross_tolerances, expected_divergences, notes, report, literature; "
       "did you mean "
       "gravity?"},
      {edited("dt = 1e-5", "dt = 1e-5\nbanana = 1"),
       "bad.toml:7: run.banana: unknown key; expected one of models, tangential, coulomb_reset, "
       "no_tension, characteristic_velocity, coulomb_load, flores_impact_speed, flores_rest_speed, dt, duration, "
       "settle_time, record_every"},
      {edited("velocity = [0, 0, -1]",
              "impact = { normal_speed = 1, angle = 30, normal = [0, 0, -1], tangent = [1, 0, 0] }"),
       "bad.toml:20: bodies.ball.impact.angle: unknown key; expected one of normal_speed, speed, angle_deg, "
       "normal, tangent, partner"},
      // A key of another shape would be ignored silently.
      {edited("normal = [0, 0, 1]", "normal = [0, 0, 1]\nradius = 1"),
       "bad.toml:27: bodies.floor.radius: not used by a plate (it takes normal); remove it"},
      {with_appended("[materials.bead.cohesion]\nmodel = \"constant\"\nforce = 1\nhamaker = 1e-20\n"),
       "bad.toml:30: materials.bead.cohesion.hamaker: not used by cohesion model \"constant\" (it takes "
       "force); remove it"},
  });
}

TEST(ScenarioErrors, MissingRequiredKey) {
  expect_errors({
      {edited("radius = 0.5\n", ""),
       "bad.toml:14: bodies.ball.radius: missing required key; expected a number > 0"},
      {edited("dt = 1e-5\n", ""), "bad.toml:4: run.dt: missing required key; expected a number > 0"},
      {edited("[run]\nmodels = [\"hooke\", \"hertz\"]\ndt = 1e-5\nduration = 0.1\n", ""),
       "bad.toml:1: run: missing required table"},
      {edited("name = \"normal_impact\"", "description = \"x\""),
       "bad.toml:1: test.name: missing required key; expected a non-empty string"},
      {edited("velocity = [0, 0, -1]", "impact = { normal_speed = 1, angle_deg = 30, normal = [0, 0, -1] }"),
       "bad.toml:20: bodies.ball.impact.tangent: missing required key; expected a non-zero array of 3 "
       "numbers"},
      {with_appended("[tolerances.e_out]\nkind = \"abs\"\nvalue = 1e-3\n"),
       "bad.toml:27: tolerances.e_out.why: missing required key; expected a non-empty string"},
      {edited("name = \"normal_impact\"", "name = \"bounce\""),
       "bad.toml:1: test.kind: missing required key; expected one of stack, cohesion, normal_impact, "
       "oblique_impact, sliding, rolling, spinning, settling (test.name \"bounce\" is not a test kind)"},
  });
}

TEST(ScenarioErrors, WrongType) {
  expect_errors({
      {edited("radius = 0.5", "radius = \"half\""),
       "bad.toml:17: bodies.ball.radius: expected a number > 0, got \"half\""},
      {edited("radius = 0.5", "radius = \"0.5\""),
       "bad.toml:17: bodies.ball.radius: expected a number > 0, got \"0.5\" (a string; remove the quotes)"},
      {edited("dt = 1e-5", "dt = 1e-5\nno_tension = \"yes\""),
       "bad.toml:7: run.no_tension: expected true or false, got \"yes\""},
      // A float is not an integer, even when it is integral.
      {edited("dt = 1e-5", "dt = 1e-5\nrecord_every = 2.0"),
       "bad.toml:7: run.record_every: expected an integer >= 1, got 2.0"},
      {with_sweep("digits = 1.0\nvalues = [0.5]\n"),
       "bad.toml:30: sweep.digits: expected an integer in [0, 12], got 1.0"},
      {with_sweep("linspace = { from = 0, to = 1, count = 100.0 }\n"),
       "bad.toml:30: sweep.linspace.count: expected an integer in [2, 100000], got 100.0"},
      {edited("position = [0, 0, 0.6]", "position = 5"),
       "bad.toml:19: bodies.ball.position: expected an array of 3 numbers, got 5"},
      {edited("position = [0, 0, 0.6]", "position = [0, 0.6]"),
       "bad.toml:19: bodies.ball.position: expected an array of 3 numbers, got an array of 2 elements"},
      {edited("position = [0, 0, 0.6]", "position = [0, \"0\", 0.6]"),
       "bad.toml:19: bodies.ball.position[1]: expected a number, got \"0\" (a string; remove the quotes)"},
      {edited("velocity = [0, 0, -1]", "impact = 5"),
       "bad.toml:20: bodies.ball.impact: expected a table, got 5"},
      {with_appended("[notes]\ne_out = 5\n"), "bad.toml:28: notes.e_out: expected a non-empty string, got 5"},
  });
}

TEST(ScenarioErrors, OutOfRange) {
  expect_errors({
      {edited("radius = 0.5", "radius = -0.5"),
       "bad.toml:17: bodies.ball.radius: expected a number > 0, got -0.5"},
      {edited("radius = 0.5", "radius = 0"), "bad.toml:17: bodies.ball.radius: expected a number > 0, got 0"},
      {edited("mass = 1.0", "mass = 0.0"), "bad.toml:18: bodies.ball.mass: expected a number > 0, got 0.0"},
      {edited("restitution = 0.5", "restitution = 1.5"),
       "bad.toml:12: materials.bead.restitution: expected a number in [0, 1], got 1.5"},
      {edited("restitution = 0.5", "restitution = -0.1"),
       "bad.toml:12: materials.bead.restitution: expected a number in [0, 1], got -0.1"},
      {edited("young = 0.5e6", "young = 0"), "bad.toml:10: materials.bead.young: expected a number > 0, got 0"},
      {edited("young = 0.5e6", "young = -1e6"),
       "bad.toml:10: materials.bead.young: expected a number > 0, got -1000000.0"},
      {edited("poisson = 0.3", "poisson = 0.5"),
       "bad.toml:11: materials.bead.poisson: expected a number in (-1, 0.5), got 0.5"},
      {edited("poisson = 0.3", "poisson = -1"),
       "bad.toml:11: materials.bead.poisson: expected a number in (-1, 0.5), got -1"},
      {edited("dt = 1e-5", "dt = 0"), "bad.toml:6: run.dt: expected a number > 0, got 0"},
      {edited("duration = 0.1", "duration = -1"), "bad.toml:7: run.duration: expected a number > 0, got -1"},
      {edited("dt = 1e-5", "dt = 1"),
       "bad.toml:6: run.dt: expected a time step no longer than run.duration (0.1 s), got 1"},
      {edited("restitution = 0.5", "restitution = 0.5\nfriction = -0.3"),
       "bad.toml:13: materials.bead.friction: expected a number >= 0, got -0.3"},
      {edited("normal = [0, 0, 1]", "normal = [0, 0, 0]"),
       "bad.toml:26: bodies.floor.normal: expected a non-zero array of 3 numbers, got [0, 0, 0]"},
      {edited("velocity = [0, 0, -1]",
              "impact = { normal_speed = 1, angle_deg = 90, normal = [0, 0, -1], tangent = [1, 0, 0] }"),
       "bad.toml:20: bodies.ball.impact.angle_deg: expected a number in [0, 90), got 90"},
      {with_sweep("digits = 13\nvalues = [0.5]\n"),
       "bad.toml:30: sweep.digits: expected an integer in [0, 12], got 13"},
      {with_sweep("linspace = { from = 0, to = 1, count = 1 }\n"),
       "bad.toml:30: sweep.linspace.count: expected an integer in [2, 100000], got 1"},
      {with_sweep("ranges = [ { from = 0, to = 1, step = 0 } ]\n"),
       "bad.toml:30: sweep.ranges[0].step: expected a number > 0, got 0"},
      {with_sweep("ranges = [ { from = 0, to = 100, step = 0.0001 } ]\n"),
       "bad.toml:30: sweep.ranges[0].step: expected a step giving at most 100000 values, got 0.0001 "
       "(1000001 values)"},
  });
}

TEST(ScenarioErrors, NanAndInfinity) {
  expect_errors({
      {edited("radius = 0.5", "radius = nan"),
       "bad.toml:17: bodies.ball.radius: expected a finite number > 0, got nan"},
      {edited("young = 0.5e6", "young = inf"),
       "bad.toml:10: materials.bead.young: expected a finite number > 0, got inf"},
      {edited("dt = 1e-5", "dt = -inf"), "bad.toml:6: run.dt: expected a finite number > 0, got -inf"},
      {edited("restitution = 0.5", "restitution = +nan"),
       "bad.toml:12: materials.bead.restitution: expected a finite number in [0, 1], got nan"},
      {edited("position = [0, 0, 0.6]", "position = [0, nan, 0.6]"),
       "bad.toml:19: bodies.ball.position[1]: expected a finite number, got nan"},
      {with_sweep("values = [0.5, inf]\n"), "bad.toml:30: sweep.values[1]: expected a finite number, got inf"},
  });
}

TEST(ScenarioErrors, UnknownMaterial) {
  expect_errors({
      {edited("shape = \"sphere\"\nmaterial = \"bead\"", "shape = \"sphere\"\nmaterial = \"steel\""),
       "bad.toml:16: bodies.ball.material: expected the name of a [materials.NAME] table (one of bead), "
       "got \"steel\""},
      {edited("shape = \"plate\"\nmaterial = \"bead\"", "shape = \"plate\"\nmaterial = \"bed\""),
       "bad.toml:24: bodies.floor.material: expected the name of a [materials.NAME] table (one of bead), "
       "got \"bed\"; did you mean bead?"},
  });
}

TEST(ScenarioErrors, BadEnumString) {
  expect_errors({
      {edited("shape = \"sphere\"", "shape = \"ball\""),
       "bad.toml:15: bodies.ball.shape: expected one of sphere, plate, box, got \"ball\""},
      {edited("[\"hooke\", \"hertz\"]", "[\"hooke\", \"Hertz\"]"),
       "bad.toml:5: run.models[1]: expected one of hooke, hertz, flores, got \"Hertz\"; did you mean hertz?"},
      {edited("dt = 1e-5", "dt = 1e-5\ntangential = \"multi\""),
       "bad.toml:7: run.tangential: expected one of multistep, onestep, got \"multi\""},
      {edited("dt = 1e-5", "dt = 1e-5\ncoulomb_reset = \"spring_dashpot\""),
       "bad.toml:7: run.coulomb_reset: expected one of spring, spring_and_dashpot, got \"spring_dashpot\""},
      {edited("dt = 1e-5", "dt = 1e-5\ncoulomb_load = \"elastic\""),
       "bad.toml:7: run.coulomb_load: expected one of repulsive, net, got \"elastic\""},
      {edited("velocity = [0, 0, -1]", "velocity = [0, 0, -1]\nmotion = \"moving\""),
       "bad.toml:21: bodies.ball.motion: expected one of free, fixed, prescribed, got \"moving\""},
      {with_appended("[materials.bead.cohesion]\nmodel = \"vdw\"\n"),
       "bad.toml:28: materials.bead.cohesion.model: expected one of none, constant, dmt, perko, got \"vdw\""},
      {edited("name = \"normal_impact\"", "name = \"normal_impact\"\nkind = \"normal-impact\""),
       "bad.toml:3: test.kind: expected one of stack, cohesion, normal_impact, oblique_impact, sliding, "
       "rolling, spinning, settling, got \"normal-impact\"; did you mean normal_impact?"},
      {with_appended("[tolerances.e_out]\nkind = \"absolute\"\nvalue = 1e-3\nwhy = \"x\"\n"),
       "bad.toml:28: tolerances.e_out.kind: expected one of abs, rel, got \"absolute\""},
  });
}

TEST(ScenarioErrors, SweepTargetMissingOrNotNumeric) {
  const auto sweep_at = [](std::string_view target) {
    return with_appended("[sweep]\nname = \"x\"\ntarget = \"" + std::string(target) + "\"\nvalues = [0.5]\n");
  };
  expect_errors({
      {sweep_at("materials.bead.restitutio"),
       "bad.toml:29: sweep.target: expected a path to a numeric key in this file; materials.bead has no "
       "key \"restitutio\"; did you mean restitution?"},
      // An optional key must be written in the file to be swept.
      {sweep_at("materials.bead.friction"),
       "bad.toml:29: sweep.target: expected a path to a numeric key in this file; materials.bead has no "
       "key \"friction\""},
      {sweep_at("bodies.ball.shape"),
       "bad.toml:29: sweep.target: expected a path to a numeric key in this file; bodies.ball.shape is "
       "\"sphere\", not a number"},
      {sweep_at("bodies.ball.position[3]"),
       "bad.toml:29: sweep.target: expected a path to a numeric key in this file; bodies.ball.position has "
       "3 elements, no [3]"},
      {sweep_at("tolerances.e_out.value"),
       "bad.toml:29: sweep.target: expected a path under one of run, gravity, materials, bodies, observe "
       "(the keys of one case), got \"tolerances.e_out.value\""},
      {sweep_at("bodies..radius"),
       "bad.toml:29: sweep.target: expected a dotted path such as materials.bead.restitution or "
       "bodies.ball.position[2], got \"bodies..radius\""},
  });
}

TEST(ScenarioErrors, SweepValueValidatedAtTheSweepLine) {
  expect_errors({
      {with_sweep("values = [0.5,\n  1.5]\n"),
       "bad.toml:31: materials.bead.restitution: expected a number in [0, 1], got 1.5 (value from [sweep] e)"},
      {with_sweep("linspace = { from = 0.5, to = 2, count = 4 }\n"),
       "bad.toml:30: materials.bead.restitution: expected a number in [0, 1], got 1.5 (value from [sweep] e)"},
  });
}

TEST(ScenarioErrors, SweepRules) {
  expect_errors({
      {with_sweep(""), "bad.toml:27: sweep: expected at least one of values, linspace, ranges"},
      {with_sweep("values = [0.101, 0.102]\n"),
       "bad.toml:27: sweep.digits: expected enough digits to tell the sweep values apart; 0.101 and 0.102 "
       "both give the label \"e=0.10\""},
      {with_sweep("linspace = { from = 1, to = 0, count = 3 }\n"),
       "bad.toml:30: sweep.linspace.to: expected a number > from (1), got 0"},
      {with_sweep("values = []\n"), "bad.toml:30: sweep.values: expected a non-empty array of numbers, got an empty array"},
      {edited("name = \"normal_impact\"", "name = \"normal_impact\"\ncase = \"x\"",
              with_sweep("values = [0.5]\n")),
       "bad.toml:3: test.case: expected no case label when there is a [sweep] (the sweep names the cases)"},
  });
}

TEST(ScenarioErrors, ModelsBodiesAndTolerancesRules) {
  const std::string impact_with_tangent =
      "impact = { normal_speed = 1, angle_deg = 30, normal = [0, 0, -1], tangent = [1, 0, -1] }";
  expect_errors({
      {edited("[\"hooke\", \"hertz\"]", "[\"hooke\", \"hooke\"]"),
       "bad.toml:5: run.models[1]: expected each model at most once, got \"hooke\" again"},
      {edited("[\"hooke\", \"hertz\"]", "[]"),
       "bad.toml:5: run.models: expected a non-empty array of hooke, hertz, flores, got an empty array"},
      {edited("velocity = [0, 0, -1]", "velocity = [0, 0, -1]\n" + impact_with_tangent),
       "bad.toml:21: bodies.ball.impact: expected either velocity (line 20) or impact, not both"},
      {edited("velocity = [0, 0, -1]", "velocity = [0, 0, -1]\nmotion = \"fixed\""),
       "bad.toml:20: bodies.ball.velocity: expected zero for a fixed body (it never moves), got [0, 0, -1]; "
       "use motion = \"prescribed\" to move it at a constant velocity"},
      {edited("normal = [0, 0, 1]", "normal = [0, 0, 1]\nmotion = \"free\""),
       "bad.toml:27: bodies.floor.motion: expected \"fixed\" for a plate (plates never move), got \"free\""},
      {with_appended("[tolerances.e_out]\nkind = \"abs\"\nvalue = 1e-3\nmodels = [\"flores\"]\nwhy = \"x\"\n"),
       "bad.toml:30: tolerances.e_out.models[0]: expected one of the models in run.models (hooke, hertz), "
       "got \"flores\""},
      {with_appended("[tolerances.e_out]\nkind = \"abs\"\nvalue = 0\nwhy = \"x\"\n"),
       "bad.toml:29: tolerances.e_out.value: expected a number > 0, got 0"},
      {with_appended("[tolerances.e_out]\nkind = \"abs\"\nvalue = 1e-3\nwhy = \"\"\n"),
       "bad.toml:30: tolerances.e_out.why: expected a non-empty string, got \"\""},
  });
  const std::string skew = error_of(edited("velocity = [0, 0, -1]", impact_with_tangent));
  EXPECT_EQ(skew.rfind("bad.toml:20: bodies.ball.impact.tangent: expected a direction perpendicular to "
                       "bodies.ball.impact.normal (|n.t| < 1e-9 after normalising), got n.t = 0.7071",
                       0),
            0u)
      << skew;
}

// A tolerance that names its metric and its codes: two tables can hold one metric, one of them for
// LAMMPS alone; a code label the registry does not know is an error naming the line and the key.
TEST(ScenarioTolerances, MetricAndCodes) {
  const Scenario s = parse_scenario(
      with_appended("[cross_tolerances.e_out]\nkind = \"abs\"\nvalue = 2e-3\nwhy = \"all\"\n"
                    "[cross_tolerances.lammps_e_out]\nmetric = \"e_out\"\ncodes = [\"lammps\", \"lammps (naive)\"]\n"
                    "kind = \"abs\"\nvalue = 1e-7\nwhy = \"same laws\"\n"),
      "ok.toml");
  ASSERT_EQ(s.cross_tolerances.size(), 2u);
  EXPECT_EQ(s.cross_tolerances[0].metric, "e_out");
  EXPECT_TRUE(s.cross_tolerances[0].codes.empty());
  EXPECT_EQ(s.cross_tolerances[1].metric, "e_out");
  EXPECT_EQ(s.cross_tolerances[1].codes, (std::vector<std::string>{"lammps", "lammps (naive)"}));
  EXPECT_EQ(s.cross_tolerances[1].value, 1e-7);
  const std::string message = error_of(with_appended(
      "[cross_tolerances.x]\nmetric = \"e_out\"\ncodes = [\"lamps\"]\nkind = \"abs\"\nvalue = 1e-7\nwhy = \"y\"\n"));
  EXPECT_EQ(message.rfind("bad.toml:29: cross_tolerances.x.codes[0]: expected a code label (solver, lammps, "
                          "lammps (naive), yade, bullet, chrono-recorded), got \"lamps\"; did you mean lammps?",
                          0),
            0u)
      << message;
}

TEST(ScenarioErrors, FileNamesInMessages) {
  const std::string bad = (std::filesystem::path(testing::TempDir()) /
                           ("demcheck_scenario_bad_radius_" + std::to_string(::getpid()) + ".toml"))
                              .string();
  std::ofstream(bad) << ScenarioText(kMinimal).set("bodies.ball.radius", "-0.5").str();
  try {
    load_scenario(bad);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":17: bodies.ball.radius: expected a number > 0, got -0.5");
  }
  try {
    load_scenario(kDataDir + "/scenarios/no_such_file.toml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              kDataDir + "/scenarios/no_such_file.toml: cannot read the scenario file: No such file or directory");
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace demcheck
