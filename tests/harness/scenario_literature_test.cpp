// [literature.METRIC]: published values parsed, validated like every table, and graded into rows
// with reference "literature".
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/scenario_errors.h"
#include "harness/compare/compare.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

using test::ScenarioText;

// kSphereOnPlate (26 lines) with `extra` appended from line 27 on.
std::string with_literature(std::string_view extra) { return ScenarioText(test::kSphereOnPlate).append(extra).str(); }

using test::error_of;

TEST(ScenarioLiterature, ParsesEveryKey) {
  const Scenario s = parse_scenario(
      with_literature("[literature.contact_time]\nvalue = 4.0e-5\nuncertainty = 1e-6\nsource = \"Paper (2011), "
                      "Table 2\"\nmodels = [\"hertz\"]\ncases = [\"base\"]\n"
                      "[literature.overlap]\nmetric = \"max_overlap\"\nvalue = 2e-5\nrelative_uncertainty = 0.01\n"
                      "source = \"Paper (2011)\"\n"),
      "lit.toml");
  ASSERT_EQ(s.literature.size(), 2u);
  const LiteratureValue& t = s.literature[0];
  EXPECT_EQ(t.metric, "contact_time");
  EXPECT_EQ(t.value, 4.0e-5);
  EXPECT_EQ(t.uncertainty, 1e-6);
  EXPECT_FALSE(t.relative);
  EXPECT_EQ(t.source, "Paper (2011), Table 2");
  EXPECT_EQ(t.models, std::vector<std::string>{"hertz"});
  EXPECT_EQ(t.cases, std::vector<std::string>{"base"});
  const LiteratureValue& o = s.literature[1];
  EXPECT_EQ(o.metric, "max_overlap");
  EXPECT_TRUE(o.relative);
  EXPECT_EQ(o.uncertainty, 0.01);
  EXPECT_TRUE(o.models.empty());
  EXPECT_TRUE(o.cases.empty());
}

TEST(ScenarioLiterature, BadInputNamesFileLineKeyAndWhatWasExpected) {
  const std::string head = "[literature.e_out]\n";  // line 27
  const std::vector<std::pair<std::string, std::string>> cases{
      {head + "value = 0.5\nuncertainty = 1e-3\nsource = \"P\"\nsorce = \"x\"\n",
       "bad.toml:31: literature.e_out.sorce: unknown key; expected one of metric, value, uncertainty, "
       "relative_uncertainty, source, why, cases, models; did you mean source?"},
      {head + "value = \"half\"\nuncertainty = 1e-3\nsource = \"P\"\n",
       "bad.toml:28: literature.e_out.value: expected a number, got \"half\""},
      {head + "value = 0.5\nsource = \"P\"\n",
       "bad.toml:27: literature.e_out.uncertainty: missing required key; expected a number > 0 (absolute; or "
       "relative_uncertainty, relative to |value|)"},
      {head + "value = 0.5\nuncertainty = 1e-3\nrelative_uncertainty = 0.1\nsource = \"P\"\n",
       "bad.toml:30: literature.e_out.relative_uncertainty: expected either uncertainty (line 29) or "
       "relative_uncertainty, not both"},
      {head + "value = 0.5\nuncertainty = -1\nsource = \"P\"\n",
       "bad.toml:29: literature.e_out.uncertainty: expected a number > 0, got -1"},
      {head + "value = 0.5\nuncertainty = 1e-3\n",
       "bad.toml:27: literature.e_out.source: missing required key; expected a non-empty string"},
      {head + "value = 0.5\nuncertainty = 1e-3\nsource = \"P\"\nmodels = [\"flores\"]\n",
       "bad.toml:31: literature.e_out.models[0]: expected one of the models in run.models (hooke, hertz), got "
       "\"flores\""},
      {head + "value = 0.5\nuncertainty = 1e-3\nsource = \"P\"\ncases = [\"basee\"]\n",
       "bad.toml:31: literature.e_out.cases[0]: expected a case label of this scenario (one of base), got "
       "\"basee\"; did you mean base?"},
      {head + "value = 0.5\nuncertainty = 1e-3\nsource = \"P\"\ncases = [\"sweep\"]\n",
       "bad.toml:31: literature.e_out.cases[0]: expected a case label of this scenario (one of base), got "
       "\"sweep\""},
      {"[literature]\ne_out = 0.5\n", "bad.toml:28: literature.e_out: expected a table, got 0.5"},
  };
  for (const auto& [extra, message] : cases) EXPECT_EQ(error_of(with_literature(extra)), message) << extra;
}

CodeResults results_of(const Scenario& s, const std::string& code, double e_out) {
  CodeResults out;
  out.code = code;
  out.results.resize(s.cases.size());
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    out.results[k].source = &s.cases[k];
    out.results[k].run.status = "ok";
    out.results[k].observables.values["e_out"] = e_out;
  }
  return out;
}

std::vector<Row> literature_rows(const std::vector<Row>& rows) {
  std::vector<Row> out;
  for (const Row& r : rows)
    if (r.reference == "literature") out.push_back(r);
  return out;
}

TEST(CompareLiterature, EveryCodeIsGradedAgainstThePublishedValue) {
  const Scenario s = parse_scenario(
      with_literature("[literature.e_out]\nvalue = 0.5\nuncertainty = 1e-3\nsource = \"Paper (2011), Fig. 4\"\n"
                      "models = [\"hertz\"]\nwhy = \"read off the figure\"\n"),
      "lit.toml");
  const std::vector<Row> near = literature_rows(compare_with_analytic(s, results_of(s, "yade", 0.5005)));
  ASSERT_EQ(near.size(), 1u);  // hertz only
  EXPECT_EQ(near[0].model, "hertz");
  EXPECT_EQ(near[0].code, "yade");
  EXPECT_EQ(near[0].expected, 0.5);
  EXPECT_EQ(near[0].tol, 1e-3);
  EXPECT_EQ(near[0].tol_kind, "abs");
  EXPECT_EQ(near[0].status, "pass");
  EXPECT_EQ(near[0].note, "Paper (2011), Fig. 4; read off the figure");
  const std::vector<Row> far = literature_rows(compare_with_analytic(s, results_of(s, "yade", 0.502)));
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].status, "fail");
}

TEST(CompareLiterature, RelativeUncertaintyAndAMetricTheCodeDoesNotMeasure) {
  const Scenario s = parse_scenario(
      with_literature("[literature.e_out]\nvalue = 0.5\nrelative_uncertainty = 0.01\nsource = \"P\"\n"
                      "[literature.contact_time]\nvalue = 0.02\nuncertainty = 1e-3\nsource = \"Q\"\n"),
      "lit.toml");
  const std::vector<Row> rows = literature_rows(compare_with_analytic(s, results_of(s, "solver", 0.504)));
  ASSERT_EQ(rows.size(), 4u);  // two values x two models
  for (const Row& r : rows) {
    if (r.metric == "e_out") {
      EXPECT_EQ(r.tol_kind, "rel");
      EXPECT_EQ(r.status, "pass");  // 0.8% off
    } else {
      EXPECT_TRUE(std::isnan(r.value));
      EXPECT_EQ(r.status, "fail");  // a published value no code measured is not a pass
      EXPECT_NE(r.note.find("does not measure contact_time"), std::string::npos);
    }
  }
}

TEST(CompareLiterature, ACaseListLimitsTheRows) {
  const Scenario s = parse_scenario(
      with_literature("[sweep]\nname = \"e\"\ntarget = \"materials.bead.restitution\"\nvalues = [0.5, 0.9]\n"
                      "digits = 1\n[literature.e_out]\nvalue = 0.9\nuncertainty = 1e-3\nsource = \"P\"\n"
                      "cases = [\"e=0.9\"]\n"),
      "lit.toml");
  const std::vector<Row> rows = literature_rows(compare_with_analytic(s, results_of(s, "solver", 0.9)));
  ASSERT_EQ(rows.size(), 2u);  // e=0.9 of each model
  for (const Row& r : rows) EXPECT_EQ(r.case_label, "e=0.9");
}

}  // namespace
}  // namespace demcheck
