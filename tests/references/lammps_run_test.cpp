// The LAMMPS reference through the real `lmp` (skipped when it is not installed): a short head-on
// impact against the closed form e' = e and the solver, a small settling bed carried by its box, and
// thinned dump frames that keep the sliding flag of every step. The deck, the dump parser and the
// failure handling: lammps_test.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/observe/observables.h"
#include "harness/run/solver_runner.h"
#include "harness/scenario/scenario.h"
#include "demcheck/lammps/lammps.h"
#include "support/cases.h"
#include "support/paths.h"
#include "support/scratch.h"

namespace demcheck::lammps {
namespace {

namespace fs = std::filesystem;
using test::cases_of;
using test::load_bundled;

fs::path temp_dir(const std::string& name) { return test::scratch_dir("lammps-test", name); }

bool real_lmp_available() {
  return std::getenv("DEMCHECK_LMP") == nullptr && !lmp_program().empty() &&
         std::system("command -v lmp > /dev/null 2>&1") == 0;
}

// End to end: the e = 0.5 Hooke head-on impact through the real lmp with a coarse dt of 1e-4 s
// (t_c = 0.0306 s here, so ~300 steps per contact). Hooke with `damping velocity` and the exact g_n
// is the linear oscillator the closed form describes; velocity Verlet at dt = t_c/300 keeps e' within
// 2.6e-3 of e, the integrator's error at that ratio: our solver gives the same e' (0.502552) at this
// dt, measured. So e' is asserted against 0.5 within 3e-3 and against our solver within 1e-5 (the
// two codes integrate the same equations with the same velocity-Verlet steps).
TEST(LammpsRun, RealLmpHonoursRestitutionForHooke) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  std::vector<Case> g = cases_of(load_bundled("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  ASSERT_EQ(g.size(), 1u);
  g[0].dt = 1e-4;
  g[0].duration = 0.06;
  const auto out = reference_code(Mapping::workaround).run_group(g, {temp_dir("e2e").string(), 60.0});
  ASSERT_EQ(out[0].status, "ok") << out[0].log;
  const Observables o = extract_observables(g[0], out[0].trajectory);
  EXPECT_NEAR(o.values.at("e_out"), 0.5, 3e-3);
  const Observables ours = extract_observables(g[0], run_solver(g[0]).trajectory);
  EXPECT_NEAR(o.values.at("e_out"), ours.values.at("e_out"), 1e-5);
}

// The real `lmp` settles a small bed (the scenario's first 40 beads) and its box carries the bed's
// weight, the closed form of test 8 (container_load_ratio 1 within the scenario's 1e-2).
TEST(LammpsRun, RealLmpSettlesABedAndTheBoxCarriesItsWeight) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  Case bed = load_bundled("8_settling.toml").cases.front();
  std::vector<BodySpec> kept;
  int beads = 0;
  for (const BodySpec& b : bed.bodies)
    if (b.shape == Shape::plate || beads++ < 40) kept.push_back(b);
  bed.bodies = kept;
  const auto out = reference_code(Mapping::workaround).run_group({bed}, {temp_dir("settling").string(), 120.0});
  ASSERT_EQ(out[0].status, "ok") << out[0].log;
  const Observables o = extract_observables(bed, out[0].trajectory);
  EXPECT_LT(o.values.at("settle_time"), bed.duration);
  EXPECT_NEAR(o.values.at("container_load_ratio"), 1.0, 1e-2);
  EXPECT_EQ(o.values.at("escaped"), 0.0);
  EXPECT_GT(o.values.at("coordination_number"), 1.0);
}

// Test 4 asks for every step; the deck dumps every 10th with a per-step stick average. The results
// must be those of per-step frames: slid_throughout, e_t and omega' on angles either side of the
// onset (61.0 deg for Hooke), against the same deck forced to dump every step (no thinning when the
// run is not a whole number of thinned frames: duration + 1 step). (Measured from 60.8 to 61.8 deg in
// 0.01-deg steps: no stick here is shorter than 10 steps, so the next test checks the flag itself.)
TEST(LammpsRun, ThinnedFramesKeepTheSlidingFlagOfEveryStep) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  std::vector<Case> thinned = cases_of(load_bundled("4_oblique_impact.toml"), NormalModel::hooke,
                                       {"phi=30.0", "phi=60.9", "phi=61.0", "phi=70.0"});
  ASSERT_EQ(thinned.size(), 4u);
  const std::string deck = make_deck(thinned, Mapping::workaround);
  EXPECT_NE(deck.find("fix stick_1 all ave/atom 1 10 10 v_stick_1"), std::string::npos);
  EXPECT_NE(deck.find("dump atoms all custom 10 "), std::string::npos);
  std::vector<Case> per_step = thinned;
  for (Case& c : per_step) c.duration += c.dt;
  EXPECT_EQ(make_deck(per_step, Mapping::workaround).find("ave/atom"), std::string::npos);
  const auto a = reference_code(Mapping::workaround).run_group(thinned, {temp_dir("thinned").string(), 120.0});
  const auto b = reference_code(Mapping::workaround).run_group(per_step, {temp_dir("per-step").string(), 120.0});
  for (std::size_t k = 0; k < thinned.size(); ++k) {
    ASSERT_EQ(a[k].status, "ok") << a[k].log;
    ASSERT_EQ(b[k].status, "ok") << b[k].log;
    EXPECT_LT(a[k].trajectory.frames.size() * 5, b[k].trajectory.frames.size());
    const Observables oa = extract_observables(thinned[k], a[k].trajectory);
    const Observables ob = extract_observables(per_step[k], b[k].trajectory);
    for (const char* m : {"slid_throughout", "e_t", "omega_out"})
      EXPECT_EQ(oa.values.at(m), ob.values.at(m)) << thinned[k].label << " " << m;
  }
  // Both sides of the onset are covered: the flag really decides something here.
  const Observables first = extract_observables(thinned[0], a[0].trajectory);
  const Observables last = extract_observables(thinned[3], a[3].trajectory);
  EXPECT_EQ(first.values.at("slid_throughout"), 0.0);
  EXPECT_EQ(last.values.at("slid_throughout"), 1.0);
}

}  // namespace
}  // namespace demcheck::lammps
