// The comparisons' choice of tolerance: a tolerance that names a code holds that code alone, and
// wins over one that names none.
#include <gtest/gtest.h>

#include "harness/compare/compare.h"
#include "harness/scenario/scenario.h"
#include "support/scenarios.h"

namespace demcheck {
namespace {

// One code's results on every case of `s`: e_out = `value` for each.
CodeResults results_of(const Scenario& s, const std::string& code, const std::string& variant, double value) {
  CodeResults out;
  out.code = code;
  out.variant = variant;
  out.results.resize(s.cases.size());
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    out.results[k].source = &s.cases[k];
    out.results[k].run.status = "ok";
    out.results[k].observables.values["e_out"] = value;
  }
  return out;
}

const Row& row_of(const std::vector<Row>& rows, const std::string& model) {
  for (const Row& r : rows)
    if (r.metric == "e_out" && r.model == model) return r;
  throw std::runtime_error("no e_out row of " + model);
}

TEST(CompareTolerances, ACodeNamedToleranceHoldsThatCodeAlone) {
  const Scenario s = parse_scenario(
      test::ScenarioText(test::kSphereOnPlate)
          .append("[cross_tolerances.e_out]\nkind = \"abs\"\nvalue = 1e-3\nwhy = \"every code\"\n"
                  "[cross_tolerances.lammps_e_out]\nmetric = \"e_out\"\ncodes = [\"lammps\"]\nmodels = [\"hertz\"]\n"
                  "kind = \"abs\"\nvalue = 1e-9\nwhy = \"the same laws\"\n")
          .str(),
      "holds.toml");
  const CodeResults solver = results_of(s, "solver", "", 0.5);
  // 1e-6 from the solver: within the tolerance for every code, outside LAMMPS's own (Hertz only).
  const std::vector<Row> lammps = compare_codes(s, results_of(s, "lammps", "", 0.5 + 1e-6), solver);
  EXPECT_EQ(row_of(lammps, "hertz").status, "fail");
  EXPECT_EQ(row_of(lammps, "hertz").tol, 1e-9);
  EXPECT_NE(row_of(lammps, "hertz").note.find("the same laws"), std::string::npos);
  EXPECT_EQ(row_of(lammps, "hooke").status, "pass");  // LAMMPS's tolerance names hertz only
  EXPECT_EQ(row_of(lammps, "hooke").tol, 1e-3);
  const std::vector<Row> naive = compare_codes(s, results_of(s, "lammps", "naive", 0.5 + 1e-6), solver);
  EXPECT_EQ(row_of(naive, "hertz").status, "pass");  // "lammps" is not "lammps (naive)"
  const std::vector<Row> yade = compare_codes(s, results_of(s, "yade", "", 0.5 + 1e-6), solver);
  EXPECT_EQ(row_of(yade, "hertz").status, "pass");
  EXPECT_EQ(row_of(yade, "hertz").tol, 1e-3);
}

}  // namespace
}  // namespace demcheck
