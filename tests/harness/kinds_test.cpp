// The registry of test kinds: its names, the scenario parser's use of them, each kind's default
// choice of kept and compared trajectories and the [report] key that overrides it, and the pictures
// it declares. The kinds' predictions: kinds_predict_test.cpp.
#include "support/scenario_errors.h"
#include "harness/kinds/kinds.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "harness/report/report_data.h"
#include "harness/scenario/scenario.h"
#include "support/paths.h"

namespace demcheck::kinds {
namespace {

// ---- the registry and the parser --------------------------------------------------------------

// A small valid file of kind KIND (a sphere above a plate), with EXTRA appended. Line 3 is the kind.
std::string scenario_text(const std::string& kind, const std::string& extra = "") {
  return "[test]\nname = \"t\"\nkind = \"" + kind + "\"\ncase = \"base\"\n\n"
         "[run]\nmodels = [\"hooke\", \"hertz\"]\ndt = 1e-5\nduration = 0.1\n\n"
         "[materials.bead]\nyoung = 0.5e6\npoisson = 0.3\nrestitution = 0.5\nfriction = 0.3\n\n"
         "[bodies.ball]\nshape = \"sphere\"\nmaterial = \"bead\"\nradius = 0.5\nmass = 1.0\n"
         "position = [0, 0, 0.6]\nvelocity = [0, 0, -1]\n\n"
         "[bodies.floor]\nshape = \"plate\"\nmaterial = \"bead\"\nposition = [0, 0, 0]\nnormal = [0, 0, 1]\n" +
         extra;
}

// The same with a sweep of e over 0.25, 0.5, 0.75 (labels e=0.25, e=0.50, e=0.75) instead of `case`.
std::string swept_text(const std::string& kind, const std::string& extra = "") {
  std::string text = scenario_text(kind, "\n[sweep]\nname = \"e\"\ntarget = \"materials.bead.restitution\"\n"
                                         "values = [0.25, 0.5, 0.75]\n" + extra);
  text.erase(text.find("case = \"base\"\n"), std::string("case = \"base\"\n").size());
  return text;
}

using test::error_of;

std::string joined_names() {
  std::string out;
  for (std::string_view name : names()) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

TEST(KindRegistry, NamesInRegistrationOrderEachOnce) {
  const std::vector<std::string_view> expected{"stack",   "cohesion", "normal_impact", "oblique_impact",
                                               "sliding", "rolling",  "spinning",      "settling"};
  EXPECT_EQ(names(), expected);
  std::set<std::string_view> unique(expected.begin(), expected.end());
  EXPECT_EQ(unique.size(), registered().size());
  for (const Kind& k : registered()) {
    EXPECT_EQ(find(k.name), &k);
    EXPECT_NE(k.observe, nullptr) << k.name;
    EXPECT_NE(k.predict, nullptr) << k.name;
    EXPECT_NE(k.pictures, nullptr) << k.name;
  }
  EXPECT_EQ(find("Stack"), nullptr);
  EXPECT_EQ(find(""), nullptr);
}

TEST(KindRegistry, ParserTakesTheKindFromTheRegistry) {
  const Scenario s = parse_scenario(scenario_text("rolling"), "x.toml");
  EXPECT_EQ(s.kind, TestKind{"rolling"});
  EXPECT_EQ(s.cases.at(0).kind, TestKind{"rolling"});
  EXPECT_FALSE(s.cases.at(0).container);
  // What a kind declares of its cases reaches them: a settling bed is a container and needs [stop].
  EXPECT_EQ(error_of(scenario_text("settling")),
            "bad.toml:1: stop: expected a [stop] table for a settling test (kinetic_energy: when the bed counts as "
            "settled)");
  EXPECT_TRUE(parse_scenario(scenario_text("settling", "\n[stop]\nkinetic_energy = 1e-6\n"), "x.toml").cases.at(0).container);
}

TEST(KindRegistry, UnknownKindListsTheRegisteredNames) {
  EXPECT_EQ(error_of(scenario_text("bounce")),
            "bad.toml:3: test.kind: expected one of " + joined_names() + ", got \"bounce\"");
  EXPECT_EQ(error_of(scenario_text("Rolling")),
            "bad.toml:3: test.kind: expected one of " + joined_names() + ", got \"Rolling\"; did you mean rolling?");
  // Without `kind`, the name must be a registered kind.
  std::string text = scenario_text("rolling");
  text.erase(text.find("kind = \"rolling\"\n"), std::string("kind = \"rolling\"\n").size());
  EXPECT_EQ(error_of(text), "bad.toml:1: test.kind: missing required key; expected one of " + joined_names() +
                                " (test.name \"t\" is not a test kind)");
}

// ---- kept and compared trajectories -------------------------------------------------------------

std::vector<std::string> compared(const Scenario& s) {
  std::vector<std::string> out;
  for (const Case& c : s.cases)
    if (compares_trajectory(s, c)) out.push_back(std::string(to_string(c.model)) + " " + c.label);
  return out;
}

std::vector<std::string> kept(const Scenario& s) {
  std::vector<std::string> out;
  for (const Case& c : s.cases)
    if (keeps_trajectory(s, c)) out.push_back(std::string(to_string(c.model)) + " " + c.label);
  return out;
}

const std::vector<std::string> kEveryCase{"hooke e=0.25", "hooke e=0.50", "hooke e=0.75",
                                          "hertz e=0.25", "hertz e=0.50", "hertz e=0.75"};

TEST(KindTrajectories, EachKindsDefault) {
  // sliding, rolling, spinning compare (and so keep) every case.
  for (const char* kind : {"sliding", "rolling", "spinning"}) {
    const Scenario s = parse_scenario(swept_text(kind), "x.toml");
    EXPECT_EQ(compared(s), kEveryCase) << kind;
    EXPECT_EQ(kept(s), kEveryCase) << kind;
  }
  // stack and cohesion keep every case for the pictures and compare none.
  for (const char* kind : {"stack", "cohesion"}) {
    const Scenario s = parse_scenario(swept_text(kind), "x.toml");
    EXPECT_TRUE(compared(s).empty()) << kind;
    EXPECT_EQ(kept(s), kEveryCase) << kind;
  }
  // The impacts keep none unless their scenario says.
  for (const char* kind : {"normal_impact", "oblique_impact"}) {
    const Scenario s = parse_scenario(swept_text(kind), "x.toml");
    EXPECT_TRUE(compared(s).empty()) << kind;
    EXPECT_TRUE(kept(s).empty()) << kind;
  }
}

TEST(KindTrajectories, BundledNormalImpactComparesOneContact) {
  const Scenario s = load_scenario(test::bundled_scenario("3_normal_impact.toml"));
  const std::vector<std::string> one{"hooke e=0.500", "hertz e=0.500", "flores e=0.500"};
  EXPECT_EQ(compared(s), one);
  EXPECT_EQ(kept(s), one);
}

TEST(KindTrajectories, ScenarioKeyOverridesTheDefault) {
  // A listed case is compared and so kept; keep_trajectories adds to the kept ones.
  const Scenario listed = parse_scenario(
      swept_text("normal_impact", "\n[report]\ncompare_trajectories = [\"e=0.50\"]\nkeep_trajectories = [\"e=0.75\"]\n"),
      "x.toml");
  EXPECT_EQ(compared(listed), (std::vector<std::string>{"hooke e=0.50", "hertz e=0.50"}));
  EXPECT_EQ(kept(listed), (std::vector<std::string>{"hooke e=0.50", "hooke e=0.75", "hertz e=0.50", "hertz e=0.75"}));
  // "none" turns a kind's default off, "all" on.
  const Scenario quiet = parse_scenario(swept_text("rolling", "\n[report]\ncompare_trajectories = \"none\"\n"), "x.toml");
  EXPECT_TRUE(compared(quiet).empty());
  EXPECT_TRUE(kept(quiet).empty());
  const Scenario every = parse_scenario(swept_text("oblique_impact", "\n[report]\nkeep_trajectories = \"all\"\n"), "x.toml");
  EXPECT_TRUE(compared(every).empty());
  EXPECT_EQ(kept(every), kEveryCase);
  const Scenario stack = parse_scenario(swept_text("stack", "\n[report]\nkeep_trajectories = \"none\"\n"), "x.toml");
  EXPECT_TRUE(kept(stack).empty());
}

TEST(KindTrajectories, ReportKeyErrors) {
  // The [report] table starts at line 35 of swept_text (after the three-line [sweep]).
  EXPECT_EQ(error_of(swept_text("rolling", "\n[report]\ncompare_trajectories = [\"E=0.50\"]\n")),
            "bad.toml:36: report.compare_trajectories[0]: expected a case label of this scenario (one of e=0.25, "
            "e=0.50, e=0.75), got \"E=0.50\"; did you mean e=0.50?");
  EXPECT_EQ(error_of(swept_text("rolling", "\n[report]\nkeep_trajectories = \"some\"\n")),
            "bad.toml:36: report.keep_trajectories: expected \"all\", \"none\" or a non-empty array of case labels, "
            "got \"some\"");
  EXPECT_EQ(error_of(swept_text("rolling", "\n[report]\nkeep_trajectories = 3\n")),
            "bad.toml:36: report.keep_trajectories: expected \"all\", \"none\" or a non-empty array of case labels, "
            "got 3");
  EXPECT_EQ(error_of(swept_text("rolling", "\n[report]\nkeep_trajectories = [\"e=0.25\", \"e=0.25\"]\n")),
            "bad.toml:36: report.keep_trajectories[1]: expected each case at most once, got \"e=0.25\" again");
  EXPECT_EQ(error_of(swept_text("rolling", "\n[report]\nkeep_trajectries = \"all\"\n")),
            "bad.toml:36: report.keep_trajectries: unknown key; expected one of keep_trajectories, "
            "compare_trajectories; did you mean keep_trajectories?");
}

// ---- the pictures a kind declares -----------------------------------------------------------------

TEST(KindPictures, EveryKindDeclaresDrawablePictures) {
  // The layouts of reports/plot.py (LAYOUTS).
  const std::set<std::string> layouts{"value_against_expected", "metrics_against_metric", "moving_body",
                                      "contact_series",         "final_and_spread",       "speeds_and_side_view"};
  for (const Kind& k : registered()) {
    const nlohmann::json pictures = k.pictures("my_" + k.name);
    ASSERT_TRUE(pictures.is_array()) << k.name;
    ASSERT_FALSE(pictures.empty()) << k.name;
    for (const nlohmann::json& p : pictures) {
      EXPECT_TRUE(layouts.count(p.at("layout").get<std::string>())) << k.name << ": " << p.dump();
      EXPECT_EQ(p.at("file").get<std::string>().rfind("my_" + k.name, 0), 0u) << k.name;  // named after the test
      EXPECT_FALSE(p.at("title").get<std::string>().empty()) << k.name;
      EXPECT_FALSE(p.at("caption").get<std::string>().empty()) << k.name;
    }
  }
}

TEST(KindPictures, PlotSpecsOncePerTest) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "demcheck-kinds-plot-specs";
  std::filesystem::remove_all(dir);
  Scenario a, b, c;
  a.test = b.test = "cohesion";
  a.kind = b.kind = TestKind{"cohesion"};
  c.test = "drop";
  c.kind = TestKind{"normal_impact"};
  write_plot_specs({a, b, c}, dir.string());
  std::ifstream in(dir / "data" / "plots.json");
  const nlohmann::json specs = nlohmann::json::parse(in);
  ASSERT_EQ(specs.at("tests").size(), 2u);
  EXPECT_EQ(specs.at("tests")[0].at("test"), "cohesion");
  EXPECT_EQ(specs.at("tests")[1].at("test"), "drop");
  EXPECT_EQ(specs.at("tests")[1].at("kind"), "normal_impact");
  EXPECT_EQ(specs.at("tests")[1].at("pictures")[0].at("file"), "drop_restitution");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace demcheck::kinds
