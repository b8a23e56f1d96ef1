// The LAMMPS reference: deck generation (golden file), the dump parser (a captured dump), the
// Tsuji-coefficient inversion, failure handling with fake `lmp` binaries, and one short run of the
// real `lmp` against the closed form e' = e.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "../../references/lammps/src/mapping.h"
#include "demcheck/harness/observables.h"
#include "demcheck/harness/runner.h"
#include "demcheck/harness/scenario.h"
#include "demcheck/lammps/lammps.h"

namespace demcheck::lammps {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Compares with tests/data/lammps/<name>, or rewrites it when DEMCHECK_REGENERATE_GOLDEN=1.
void expect_golden(const std::string& name, const std::string& actual) {
  const fs::path path = fs::path(DEMCHECK_TEST_DATA) / "lammps" / name;
  const char* regenerate = std::getenv("DEMCHECK_REGENERATE_GOLDEN");
  if (regenerate != nullptr && std::string(regenerate) == "1") {
    write_text(path, actual);
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " missing: run with DEMCHECK_REGENERATE_GOLDEN=1";
  EXPECT_EQ(read_text(path), actual) << "differs from " << path << " (DEMCHECK_REGENERATE_GOLDEN=1 rewrites it)";
}

Scenario scenario(const std::string& file) { return load_scenario(std::string(DEMCHECK_SCENARIO_DIR) + "/" + file); }

// The cases of one model of a scenario, optionally only those whose label is in `labels`.
std::vector<Case> group_of(const Scenario& s, NormalModel model, const std::vector<std::string>& labels = {}) {
  std::vector<Case> g;
  for (const Case& c : s.cases)
    if (c.model == model && (labels.empty() || std::find(labels.begin(), labels.end(), c.label) != labels.end()))
      g.push_back(c);
  return g;
}

// A temp folder of this test's own.
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("demcheck-lammps-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Sets DEMCHECK_LMP for the scope of a test.
struct LmpOverride {
  explicit LmpOverride(const std::string& program) { ::setenv("DEMCHECK_LMP", program.c_str(), 1); }
  ~LmpOverride() { ::unsetenv("DEMCHECK_LMP"); }
};

fs::path fake_lmp(const fs::path& dir, const std::string& body) {
  const fs::path p = dir / "fake-lmp";
  write_text(p, "#!/bin/sh\n" + body + "\n");
  fs::permissions(p, fs::perms::owner_all);
  return p;
}

bool real_lmp_available() { return std::getenv("DEMCHECK_LMP") == nullptr && !lmp_program().empty() && std::system("command -v lmp > /dev/null 2>&1") == 0; }

TEST(LammpsTsuji, CoefficientMakesThePolynomialHonourE) {
  // alpha(e) = sqrt(5)(-ln e)/sqrt(pi^2 + ln^2 e): at e = 0.5, sqrt(5) 0.693147 / sqrt(9.869604 + 0.480453)
  // = 1.549920 / 3.217151 = 0.481769.
  EXPECT_NEAR(detail::hertz_alpha(0.5), 0.481769, 1e-6);
  // The bisection solves the polynomial to round-off.
  for (double e : {0.0, 0.01, 0.1, 0.3, 0.5, 0.9, 0.99, 1.0})
    EXPECT_NEAR(detail::tsuji_polynomial(detail::tsuji_coefficient(e)), detail::hertz_alpha(e), 1e-12) << e;
  // Small e needs a negative argument (SPEC 10); e = 1 needs one above 1 (the fit leaves 3e-4 at 1).
  EXPECT_LT(detail::tsuji_coefficient(0.01), 0.0);
  EXPECT_GT(detail::tsuji_coefficient(1.0), 1.0);
  // The polynomial decreases monotonically over the bisection bracket [-0.5, 1.1].
  for (double x = -0.5; x < 1.1 - 1e-3; x += 1e-3) EXPECT_GT(detail::tsuji_polynomial(x), detail::tsuji_polynomial(x + 1e-3)) << x;
}

TEST(LammpsMapping, UnavailableCasesSayWhy) {
  EXPECT_NE(unavailable_reason(scenario("3_normal_impact.toml").cases.back()), "");  // flores comes last
  EXPECT_NE(unavailable_reason(group_of(scenario("5_sliding.toml"), NormalModel::hooke).front()).find("box"),
            std::string::npos);
  EXPECT_NE(unavailable_reason(group_of(scenario("2_cohesion.toml"), NormalModel::hooke).front()).find("cohesion"),
            std::string::npos);
  EXPECT_EQ(unavailable_reason(group_of(scenario("6_rolling.toml"), NormalModel::hertz).front()), "");
}

// The naive mapping differs from the workaround only in Hertz (wall, Tsuji, Mindlin) and twisting;
// where the decks agree line for line the harness runs them once (ReferenceCode::input_key).
TEST(LammpsMapping, InputKeyIsEqualExactlyWhereTheDecksAre) {
  const ReferenceCode workaround = reference_code(Mapping::workaround);
  const ReferenceCode naive = reference_code(Mapping::naive);
  const auto same = [&](const std::vector<Case>& g) { return workaround.input_key(g) == naive.input_key(g); };
  const Scenario impact = scenario("3_normal_impact.toml");
  const std::vector<Case> hooke = group_of(impact, NormalModel::hooke);
  EXPECT_TRUE(same(hooke));
  EXPECT_NE(workaround.input_key(hooke), "");
  EXPECT_FALSE(same(group_of(impact, NormalModel::hertz)));
  EXPECT_FALSE(same(group_of(scenario("7_spinning.toml"), NormalModel::hooke)));  // twisting sds / marshall
  // the key is the deck without its header line, which names the mapping
  const std::string deck = make_deck(hooke, Mapping::workaround);
  EXPECT_NE(workaround.input_key(hooke).find(deck.substr(deck.find('\n') + 1)), std::string::npos);
  // a group with nothing to run has no key: nothing to share
  EXPECT_EQ(workaround.input_key(group_of(scenario("2_cohesion.toml"), NormalModel::hooke)), "");
}

TEST(LammpsDeck, MatchesGoldenFiles) {
  const Scenario impact = scenario("3_normal_impact.toml");
  expect_golden("normal_impact_hooke.in", make_deck(group_of(impact, NormalModel::hooke, {"e=0.500", "e=0.900"}),
                                                    Mapping::workaround));
  const Scenario spin = scenario("7_spinning.toml");
  expect_golden("spinning_hertz.in", make_deck(group_of(spin, NormalModel::hertz), Mapping::workaround));
  expect_golden("spinning_hertz_naive.in", make_deck(group_of(spin, NormalModel::hertz), Mapping::naive));
}

TEST(LammpsDump, ParsesCapturedDumps) {
  // Captured from `lmp` running tests/data/lammps/normal_impact_hooke.in (first frames, both dumps).
  const fs::path dir = fs::path(DEMCHECK_TEST_DATA) / "lammps";
  std::vector<DumpFrame> frames = parse_atom_dump(read_text(dir / "captured_atoms.dump"));
  parse_pair_dump(read_text(dir / "captured_pairs.dump"), frames);
  ASSERT_GE(frames.size(), 3u);
  EXPECT_EQ(frames[0].step, 0);
  ASSERT_EQ(frames[0].atoms.size(), 4u);
  EXPECT_EQ(frames[0].atoms[1].id, 2);
  EXPECT_DOUBLE_EQ(frames[0].atoms[0].velocity.z(), 1.0);
  EXPECT_DOUBLE_EQ(frames[0].atoms[1].velocity.z(), -1.0);
  // The two cases of the deck sit case_spacing apart along y.
  EXPECT_GT(frames[0].atoms[2].position.y() - frames[0].atoms[0].position.y(), 10.0);
  // A frame in contact lists each case's pair once; the force on atom 1 pushes it down (-z).
  const DumpFrame& last = frames.back();
  ASSERT_EQ(last.pairs.size(), 2u);
  EXPECT_EQ(last.pairs[0].atom_1 + last.pairs[0].atom_2, 3);
  EXPECT_LT(last.pairs[0].force_on_1.z(), 0.0);
  EXPECT_LT(last.pairs[0].distance, 1.0);
  EXPECT_THROW(parse_atom_dump("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n"), std::runtime_error);
}

TEST(LammpsRun, MissingBinaryIsUnavailable) {
  LmpOverride lmp("demcheck-no-such-lmp-binary");
  const std::vector<Case> g = group_of(scenario("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  const auto out = reference_code(Mapping::workaround).run_group(g, {temp_dir("missing").string(), 10.0});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, "unavailable");
  EXPECT_EQ(out[0].log, "demcheck-no-such-lmp-binary not found in PATH");
}

TEST(LammpsRun, NonZeroExitFailsWithLogPaths) {
  const fs::path dir = temp_dir("exit1");
  LmpOverride lmp(fake_lmp(dir, "echo broken; exit 1").string());
  const std::vector<Case> g = group_of(scenario("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  const auto out = reference_code(Mapping::workaround).run_group(g, {(dir / "work").string(), 10.0});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, "failed");
  EXPECT_NE(out[0].log.find("exited with code 1"), std::string::npos) << out[0].log;
  EXPECT_NE(out[0].log.find((dir / "work" / "lmp.out").string()), std::string::npos) << out[0].log;
  EXPECT_NE(out[0].log.find((dir / "work" / "in.lammps").string()), std::string::npos) << out[0].log;
  EXPECT_TRUE(fs::exists(dir / "work" / "in.lammps"));
}

TEST(LammpsRun, HangTimesOut) {
  const fs::path dir = temp_dir("hang");
  LmpOverride lmp(fake_lmp(dir, "sleep 60").string());
  const std::vector<Case> g = group_of(scenario("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  const auto start = std::chrono::steady_clock::now();
  const auto out = reference_code(Mapping::workaround).run_group(g, {(dir / "work").string(), 1.0});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, "failed");
  EXPECT_NE(out[0].log.find("timed out"), std::string::npos) << out[0].log;
}

TEST(LammpsRun, FakeBinaryWithoutDumpsFailsUnreadable) {
  const fs::path dir = temp_dir("nodump");
  LmpOverride lmp(fake_lmp(dir, "exit 0").string());
  const std::vector<Case> g = group_of(scenario("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  const auto out = reference_code(Mapping::workaround).run_group(g, {(dir / "work").string(), 10.0});
  EXPECT_EQ(out[0].status, "failed");
  EXPECT_NE(out[0].log.find("atoms_0.dump"), std::string::npos) << out[0].log;
}

// End to end: the e = 0.5 Hooke head-on impact through the real lmp with a coarse dt of 1e-4 s
// (t_c = 0.0306 s here, so ~300 steps per contact). Hooke with `damping velocity` and the exact g_n
// is the linear oscillator the closed form describes; velocity Verlet at dt = t_c/300 keeps e' within
// 2.6e-3 of e, the integrator's error at that ratio: our solver gives the same e' (0.502552) at this
// dt, measured. So e' is asserted against 0.5 within 3e-3 and against our solver within 1e-5 (the
// two codes integrate the same equations with the same velocity-Verlet steps).
TEST(LammpsRun, RealLmpHonoursRestitutionForHooke) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  std::vector<Case> g = group_of(scenario("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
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

// A settling bed is a container: a fix wall/gran per plate on every atom, on the side the bed lies,
// and [stop] as fix halt at the kinetic-energy threshold from min_time on; other cases with several
// plates, tilted walls or twisting between spheres say why they are not mapped.
TEST(LammpsMapping, ASettlingBedIsAContainerOfAxisAlignedWalls) {
  const Case bed = scenario("8_settling.toml").cases.front();
  ASSERT_EQ(unavailable_reason(bed), "");
  const std::string deck = make_deck({bed}, Mapping::workaround);
  for (const char* wall : {"zplane 0 NULL\n", "xplane 0 NULL\n", "xplane NULL 0.006\n", "yplane 0 NULL\n",
                           "yplane NULL 0.006\n"})
    EXPECT_NE(deck.find(wall), std::string::npos) << wall;
  std::size_t walls = 0;
  for (std::size_t at = deck.find("fix container_"); at != std::string::npos; at = deck.find("fix container_", at + 1))
    ++walls;
  EXPECT_EQ(walls, 5u);
  EXPECT_NE(deck.find("run 10000\nfix settled all halt 500 v_kinetic_energy < 1e-09 error continue\nrun 290000\n"),
            std::string::npos);  // min_time 0.02 s = 10000 steps of 2 us; duration 0.6 s
  EXPECT_EQ(deck.find("f_wall_"), std::string::npos);  // no wall contact columns: none is read back

  Case tilted = bed;
  for (BodySpec& b : tilted.bodies)
    if (b.name == "wall_x0") b.normal = Vec3(1.0, 1.0, 0.0);
  EXPECT_NE(unavailable_reason(tilted).find("axis-aligned"), std::string::npos);
  Case not_a_bed = bed;
  not_a_bed.container = false;
  EXPECT_NE(unavailable_reason(not_a_bed).find("in a container only"), std::string::npos);
  Case twisting = bed;
  twisting.materials.at("glass").spinning_friction = 0.1;
  EXPECT_NE(unavailable_reason(twisting).find("twisting"), std::string::npos);
}

// The real `lmp` settles a small bed (the scenario's first 40 beads) and its box carries the bed's
// weight, the closed form of test 8 (container_load_ratio 1 within the scenario's 1e-2).
TEST(LammpsRun, RealLmpSettlesABedAndTheBoxCarriesItsWeight) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  Case bed = scenario("8_settling.toml").cases.front();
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
  std::vector<Case> thinned = group_of(scenario("4_oblique_impact.toml"), NormalModel::hooke,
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

// A thinned frame's f_stick_<wall> column: any stuck step since the previous frame (a positive
// average) marks the atom stuck, which trajectory.cpp turns into sliding = false.
TEST(LammpsDump, StickAverageColumnMarksTheAtomStuck) {
  const std::string dump =
      "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz f_wall_1[1] f_wall_1[2] "
      "f_wall_1[3] f_wall_1[4] f_stick_1\n"
      "1 0 0 0.5 1 0 -1 0 0 0 0 0 0 0 0 0 1 -0.3 0 1 0.1\n"
      "2 0 5 0.5 1 0 -1 0 0 0 0 0 0 0 0 0 1 -0.3 0 1 0\n";
  const std::vector<DumpFrame> frames = parse_atom_dump(dump);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].atoms.size(), 2u);
  EXPECT_TRUE(frames[0].atoms[0].stuck);   // stuck at 1 of the 10 steps
  EXPECT_FALSE(frames[0].atoms[1].stuck);  // slid at every step
  EXPECT_TRUE(frames[0].atoms[0].wall_contact);
}

// Measurement over whole scenarios (slow; run with --gtest_also_run_disabled_tests): prints the
// observables for the report in docs/references/lammps.md.
TEST(LammpsMeasure, DISABLED_Scenarios) {
  const char* files[] = {"1_stack.toml", "3_normal_impact.toml", "4_oblique_impact.toml", "6_rolling.toml", "7_spinning.toml"};
  const char* only = std::getenv("DEMCHECK_LAMMPS_MEASURE");  // one scenario file, or all
  for (const char* file : files) {
    if (only != nullptr && std::string(only) != file) continue;
    const Scenario s = scenario(file);
    for (NormalModel model : {NormalModel::hooke, NormalModel::hertz}) {
      for (Mapping mapping : {Mapping::workaround, Mapping::naive}) {
        const std::vector<Case> g = group_of(s, model);
        const auto start = std::chrono::steady_clock::now();
        const auto out = reference_code(mapping).run_group(
            g, {temp_dir(std::string(file) + to_string(model) + to_string(mapping)).string(), 300.0});
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "== " << file << " " << to_string(model) << " " << to_string(mapping) << " wall " << wall << " s\n";
        double max_err = 0.0;
        for (std::size_t k = 0; k < g.size(); ++k) {
          if (out[k].status != "ok") {
            std::cout << g[k].label << " " << out[k].status << " " << out[k].log << "\n";
            continue;
          }
          const Observables o = extract_observables(g[k], out[k].trajectory);
          if (g[k].kind == TestKind{"normal_impact"}) {
            max_err = std::max(max_err, std::abs(o.values.at("e_out") - g[k].sweep_value));
            continue;
          }
          if (g[k].kind == TestKind{"oblique_impact"} && g[k].sweep_value < 60.0 && std::fmod(g[k].sweep_value, 10.0) != 0.0)
            continue;
          std::cout << g[k].label;
          for (const auto& [name, v] : o.values) std::cout << " " << name << "=" << v;
          std::cout << "\n";
        }
        if (s.kind == TestKind{"normal_impact"}) std::cout << "max |e'-e| = " << max_err << "\n";
      }
    }
  }
}

}  // namespace
}  // namespace demcheck::lammps
