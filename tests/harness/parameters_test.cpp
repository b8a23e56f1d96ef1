// What the solver reports it was given (its own pair laws, against hand-computed numbers), the
// difference mark, parameters.json (written, read back) and the side-by-side table.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "../support/hand_computed.h"
#include "harness/report/parameters.h"
#include "harness/run/solver_runner.h"
#include "support/files.h"
#include "support/scratch.h"

namespace demcheck {
namespace {

using namespace demcheck::hand_computed;

Case two_spheres(NormalModel model) {
  Case c;
  c.test = "normal_impact";
  c.label = "e=0.500";
  c.model = model;
  Material m;
  m.young = kYoung;
  m.poisson = kPoisson;
  m.restitution = kRestitution;
  m.friction = 0.3;
  c.materials["bead"] = m;
  for (int k = 0; k < 2; ++k) {
    BodySpec b;
    b.name = k == 0 ? "a" : "b";
    b.material = "bead";
    b.radius = 0.5;
    b.mass = 1.0;
    b.position = Vec3(0, 0, 1.1 * k);
    c.bodies.push_back(b);
  }
  return c;
}

const GivenParameter* find(const std::vector<GivenParameter>& given, const std::string& name) {
  for (const GivenParameter& p : given)
    if (p.name == name) return &p;
  return nullptr;
}

void expect_hand(const std::vector<GivenParameter>& given, const std::string& name, double expected) {
  const GivenParameter* p = find(given, name);
  ASSERT_NE(p, nullptr) << name;
  EXPECT_NEAR(p->normalised, expected, kRelativeTolerance * std::abs(expected)) << name;
  EXPECT_EQ(p->contact, "a-b");
  EXPECT_FALSE(p->definition.empty());
}

TEST(SolverGiven, HookeAndHertzPairLawsAsComputedByHand) {
  const std::vector<GivenParameter> hooke = solver_given(two_spheres(NormalModel::hooke));
  expect_hand(hooke, "k_n", kHookeStiffness);
  expect_hand(hooke, "g_n", kHookeDamping);
  expect_hand(hooke, "e_n", kRestitution);
  expect_hand(hooke, "k_t", kHookeStiffness);
  expect_hand(hooke, "g_t", kHookeDamping);
  expect_hand(hooke, "mu_s", 0.3);
  EXPECT_EQ(find(hooke, "mu_r"), nullptr) << "no rolling resistance: not listed";

  const std::vector<GivenParameter> hertz = solver_given(two_spheres(NormalModel::hertz));
  expect_hand(hertz, "k_n", kHertzStiffnessPair);
  expect_hand(hertz, "g_n", kHertzDamping);
  EXPECT_EQ(find(hertz, "k_n")->unit, "N/m^1.5");
  // The runner reports the same list with its run.
  EXPECT_EQ(run_solver(two_spheres(NormalModel::hertz)).given.size(), hertz.size());
}

TEST(GivenMark, MoreThanOnePartPerMillionFromTheSolver) {
  EXPECT_FALSE(differs_from_solver(1.0, 1.0));
  EXPECT_FALSE(differs_from_solver(1.0 + 0.5e-6, 1.0));
  EXPECT_TRUE(differs_from_solver(1.0 + 2e-6, 1.0));
  EXPECT_TRUE(differs_from_solver(1.3, 1.0));
  EXPECT_TRUE(differs_from_solver(1e-9, 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(differs_from_solver(nan, 1.0)) << "nothing to compare";
  EXPECT_FALSE(differs_from_solver(1.0, nan));
}

std::vector<ParameterEntry> entries() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto k_n = [](double normalised, double value) {
    return GivenParameter{"ball-plate", "k_n", "kn", value, "N/m^2", normalised, "N/m^1.5: |F| = K"};
  };
  std::vector<ParameterEntry> e;
  for (const std::string c : {"v0=1", "v0=2"}) {
    e.push_back({"rolling", "6_rolling.toml", c, "hertz", "solver", "", {k_n(100.0, 100.0)}});
    e.push_back({"rolling", "6_rolling.toml", c, "hertz", "lammps", "", {k_n(100.0, 141.4)}});
    e.push_back({"rolling", "6_rolling.toml", c, "hertz", "lammps", "naive", {k_n(c == "v0=1" ? 130.0 : 100.0, nan)}});
  }
  return e;
}

TEST(ParametersJson, WritesEveryEntryAndReadsItBack) {
  const std::filesystem::path dir = test::scratch_dir("parameters", "json");
  write_parameters_json(entries(), dir.string());
  const std::string text = test::read_text(dir / "parameters.json");
  EXPECT_NE(text.find("\"value\": null"), std::string::npos) << "NaN is written as null";
  const std::vector<ParameterEntry> back = read_parameters_json(dir.string());
  ASSERT_EQ(back.size(), 6u);
  EXPECT_EQ(back[2].variant, "naive");
  EXPECT_EQ(back[2].given[0].normalised, 130.0);
  EXPECT_TRUE(std::isnan(back[2].given[0].value));
  EXPECT_EQ(back[1].given[0].code_keyword, "kn");
  // the same entries give the same bytes
  write_parameters_json(back, dir.string());
  EXPECT_EQ(test::read_text(dir / "parameters.json"), text);
  EXPECT_TRUE(read_parameters_json((dir / "absent").string()).empty());
}

TEST(ParametersTable, MarksTheCodeThatDiffersAndGivesTheSizeOverTheSweep) {
  const std::string md = parameters_markdown(entries());
  EXPECT_NE(md.find("| ball-plate | k_n | 100 | 100 | 130 ≠ |"), std::string::npos) << md;
  EXPECT_NE(md.find("lammps (naive) ball-plate k_n is +30% from the solver's (130 against 100) in 1 of 2 cases, "
                    "largest at v0=1"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("lammps ball-plate"), std::string::npos) << "the standard mapping does not differ";
  EXPECT_NE(md.find("| N/m^1.5: \\|F\\| = K |"), std::string::npos) << "a '|' in a cell is escaped";
  const std::string html = parameters_html(entries());
  EXPECT_NE(html.find("class=\"differs\""), std::string::npos);
  EXPECT_NE(html.find("title=\"kn = 141.4 N/m^2\""), std::string::npos) << html;
}

}  // namespace
}  // namespace demcheck
