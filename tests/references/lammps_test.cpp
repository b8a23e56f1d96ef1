// The LAMMPS reference: deck generation (golden file), the dump parser (a captured dump), the
// Tsuji-coefficient inversion and failure handling with fake `lmp` binaries. The real `lmp`:
// lammps_run_test.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../../references/lammps/src/layout.h"
#include "../../references/lammps/src/mapping.h"
#include "harness/scenario/scenario.h"
#include "demcheck/lammps/lammps.h"
#include "support/cases.h"
#include "support/paths.h"
#include "support/files.h"
#include "support/scratch.h"

namespace demcheck::lammps {
namespace {

namespace fs = std::filesystem;

using test::read_text;

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Compares with tests/data/lammps/<name>, or rewrites it when DEMCHECK_REGENERATE_GOLDEN=1.
void expect_golden(const std::string& name, const std::string& actual) {
  const fs::path path = fs::path(test::test_data_dir()) / "lammps" / name;
  const char* regenerate = std::getenv("DEMCHECK_REGENERATE_GOLDEN");
  if (regenerate != nullptr && std::string(regenerate) == "1") {
    write_text(path, actual);
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " missing: run with DEMCHECK_REGENERATE_GOLDEN=1";
  EXPECT_EQ(read_text(path), actual) << "differs from " << path << " (DEMCHECK_REGENERATE_GOLDEN=1 rewrites it)";
}

using test::cases_of;
using test::load_bundled;

fs::path temp_dir(const std::string& name) { return test::scratch_dir("lammps-test", name); }

// DEMCHECK_LMP set to a stand-in `lmp` for the scope of a test.
struct LmpOverride : test::ScopedEnvironment {
  explicit LmpOverride(const std::string& program) : ScopedEnvironment("DEMCHECK_LMP", program) {}
};

fs::path fake_lmp(const fs::path& dir, const std::string& body) { return test::fake_program(dir, "fake-lmp", body); }

TEST(LammpsTsuji, CoefficientMakesThePolynomialHonourE) {
  // alpha(e) = sqrt(5)(-ln e)/sqrt(pi^2 + ln^2 e): at e = 0.5, sqrt(5) 0.693147 / sqrt(9.869604 + 0.480453)
  // = 1.549920 / 3.217151 = 0.481769.
  EXPECT_NEAR(detail::hertz_alpha(0.5), 0.481769, 1e-6);
  // The bisection solves the polynomial to round-off.
  for (double e : {0.0, 0.01, 0.1, 0.3, 0.5, 0.9, 0.99, 1.0})
    EXPECT_NEAR(detail::tsuji_polynomial(detail::tsuji_coefficient(e)), detail::hertz_alpha(e), 1e-12) << e;
  // Small e needs a negative argument (physics.md sec. 10); e = 1 needs one above 1 (the fit leaves 3e-4 at 1).
  EXPECT_LT(detail::tsuji_coefficient(0.01), 0.0);
  EXPECT_GT(detail::tsuji_coefficient(1.0), 1.0);
  // The polynomial decreases monotonically over the bisection bracket [-0.5, 1.1].
  for (double x = -0.5; x < 1.1 - 1e-3; x += 1e-3) EXPECT_GT(detail::tsuji_polynomial(x), detail::tsuji_polynomial(x + 1e-3)) << x;
}

TEST(LammpsMapping, UnavailableCasesSayWhy) {
  EXPECT_NE(unavailable_reason(load_bundled("3_normal_impact.toml").cases.back()), "");  // flores comes last
  EXPECT_NE(unavailable_reason(cases_of(load_bundled("5_sliding.toml"), NormalModel::hooke).front()).find("box"),
            std::string::npos);
  EXPECT_NE(unavailable_reason(cases_of(load_bundled("2_cohesion.toml"), NormalModel::hooke).front()).find("cohesion"),
            std::string::npos);
  EXPECT_EQ(unavailable_reason(cases_of(load_bundled("6_rolling.toml"), NormalModel::hertz).front()), "");
}

// The naive mapping differs from the workaround only in Hertz (wall, Tsuji, Mindlin) and twisting;
// where the decks agree line for line the harness runs them once (ReferenceCode::input_key).
TEST(LammpsMapping, InputKeyIsEqualExactlyWhereTheDecksAre) {
  const ReferenceCode workaround = reference_code(Mapping::workaround);
  const ReferenceCode naive = reference_code(Mapping::naive);
  const auto same = [&](const std::vector<Case>& g) { return workaround.input_key(g) == naive.input_key(g); };
  const Scenario impact = load_bundled("3_normal_impact.toml");
  const std::vector<Case> hooke = cases_of(impact, NormalModel::hooke);
  EXPECT_TRUE(same(hooke));
  EXPECT_NE(workaround.input_key(hooke), "");
  EXPECT_FALSE(same(cases_of(impact, NormalModel::hertz)));
  EXPECT_FALSE(same(cases_of(load_bundled("7_spinning.toml"), NormalModel::hooke)));  // twisting sds / marshall
  // the key is the deck without its header line, which names the mapping
  const std::string deck = make_deck(hooke, Mapping::workaround);
  EXPECT_NE(workaround.input_key(hooke).find(deck.substr(deck.find('\n') + 1)), std::string::npos);
  // a group with nothing to run has no key: nothing to share
  EXPECT_EQ(workaround.input_key(cases_of(load_bundled("2_cohesion.toml"), NormalModel::hooke)), "");
}

TEST(LammpsDeck, MatchesGoldenFiles) {
  const Scenario impact = load_bundled("3_normal_impact.toml");
  expect_golden("normal_impact_hooke.in", make_deck(cases_of(impact, NormalModel::hooke, {"e=0.500", "e=0.900"}),
                                                    Mapping::workaround));
  const Scenario spin = load_bundled("7_spinning.toml");
  expect_golden("spinning_hertz.in", make_deck(cases_of(spin, NormalModel::hertz), Mapping::workaround));
  expect_golden("spinning_hertz_naive.in", make_deck(cases_of(spin, NormalModel::hertz), Mapping::naive));
}

// Every dumped number carries a double's 17 significant digits: the overlaps are read back from the
// positions, and at low gravity an overlap of 4e-7 m beside a centre 4 m up kept only 5 of 12 digits
// (the reduced-gravity stack differed from the solver by 2.6e-6 relative, physics.md sec. 7.8).
TEST(LammpsDeck, DumpsFullDoublePrecision) {
  const std::string deck = make_deck(cases_of(load_bundled("1_stack.toml"), NormalModel::hooke), Mapping::workaround);
  std::size_t formats = 0;
  for (std::size_t at = deck.find("format float"); at != std::string::npos; at = deck.find("format float", at + 1)) {
    EXPECT_EQ(deck.substr(at, 18), "format float %.17g");
    ++formats;
  }
  EXPECT_EQ(formats, 2u);  // the atoms and the sphere pairs
}

// Metres between the cases (and around them) of millimetre beads would ask LAMMPS for more
// atom-sorting bins than it allows ("Too many atom sorting bins"): the clearance shrinks with the
// beads, and stays 10 m for the 0.5 m beads of the paper's tests (the golden decks).
TEST(LammpsLayout, ClearanceShrinksWithMillimetreBeads) {
  const Scenario small = load_bundled("bench_chung_ooi_3_restitution.toml");
  const detail::Layout millimetre = detail::make_layout(cases_of(small, NormalModel::hertz), Mapping::workaround);
  EXPECT_LT(millimetre.spacing, 0.2);  // 2 reach (~5 mm) + 20 diameters (0.1 m)
  const std::string deck = make_deck(cases_of(small, NormalModel::hertz), Mapping::workaround);
  EXPECT_NE(deck.find("region domain block -0.02 0.02 "), std::string::npos) << deck.substr(0, 400);
  const Scenario paper = load_bundled("3_normal_impact.toml");
  EXPECT_GT(detail::make_layout(cases_of(paper, NormalModel::hooke), Mapping::workaround).spacing, 10.0);
}

TEST(LammpsDump, ParsesCapturedDumps) {
  // Captured from `lmp` running tests/data/lammps/normal_impact_hooke.in (first frames, both dumps).
  const fs::path dir = fs::path(test::test_data_dir()) / "lammps";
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
  const std::vector<Case> g = cases_of(load_bundled("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  const auto out = reference_code(Mapping::workaround).run_group(g, {temp_dir("missing").string(), 10.0});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, "unavailable");
  EXPECT_EQ(out[0].log, "demcheck-no-such-lmp-binary not found in PATH");
}

TEST(LammpsRun, NonZeroExitFailsWithLogPaths) {
  const fs::path dir = temp_dir("exit1");
  LmpOverride lmp(fake_lmp(dir, "echo broken; exit 1").string());
  const std::vector<Case> g = cases_of(load_bundled("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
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
  const std::vector<Case> g = cases_of(load_bundled("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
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
  const std::vector<Case> g = cases_of(load_bundled("3_normal_impact.toml"), NormalModel::hooke, {"e=0.500"});
  const auto out = reference_code(Mapping::workaround).run_group(g, {(dir / "work").string(), 10.0});
  EXPECT_EQ(out[0].status, "failed");
  EXPECT_NE(out[0].log.find("atoms_0.dump"), std::string::npos) << out[0].log;
}

// A settling bed is a container: a fix wall/gran per plate on every atom, on the side the bed lies,
// and [stop] as fix halt at the kinetic-energy threshold from min_time on; other cases with several
// plates, tilted walls or twisting between spheres say why they are not mapped.
TEST(LammpsMapping, ASettlingBedIsAContainerOfAxisAlignedWalls) {
  const Case bed = load_bundled("8_settling.toml").cases.front();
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

}  // namespace
}  // namespace demcheck::lammps
