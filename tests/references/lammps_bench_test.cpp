// The LAMMPS side of the many-sphere throughput benchmark: the deck carries the workaround mapping's
// coefficients, the data file the spheres, and failures are reported with fake `lmp` binaries. The
// real `lmp`: lammps_bench_run_test.cpp.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../../references/lammps/src/mapping.h"
#include "demcheck/core/subprocess.h"
#include "demcheck/lammps/bench.h"
#include "support/glass_lattice.h"
#include "support/scratch.h"

namespace demcheck::lammps {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

using test::glass_lattice;

// The same contacts built by hand: two equal glass spheres and a plate.
Case two_spheres_and_plate(const ManySpheres& m) {
  Case c;
  c.model = m.model;
  c.dt = m.dt;
  c.gravity = m.gravity;
  c.materials["glass"] = m.material;
  BodySpec sphere;
  sphere.material = "glass";
  sphere.radius = m.radius;
  sphere.mass = m.density * 4.0 / 3.0 * kPi * std::pow(m.radius, 3);
  BodySpec plate;
  plate.shape = Shape::plate;
  plate.material = "glass";
  c.bodies = {sphere, sphere, plate};
  return c;
}

fs::path temp_dir(const std::string& name) { return test::scratch_dir("lammps-bench-test", name); }

using EnvOverride = test::ScopedEnvironment;

fs::path fake_program(const fs::path& dir, const std::string& body) {
  return test::fake_program(dir, "fake-lmp", body);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(LammpsBenchDeck, CarriesTheMappedPairAndWallCoefficients) {
  const ManySpheres m = glass_lattice(2, 2, 2, 200, 50);
  const std::string deck = make_many_spheres_deck(m);
  const Case c = two_spheres_and_plate(m);
  const std::string pair = detail::contact_coefficients(c, c.bodies[0], c.bodies[1], false, Mapping::workaround);
  const std::string wall = detail::contact_coefficients(c, c.bodies[0], c.bodies[2], true, Mapping::workaround);
  EXPECT_NE(pair, wall);  // R_eff and M differ: r/2 and m/2 between spheres, r and m on a wall
  EXPECT_EQ(count(deck, "pair_coeff 1 1 " + pair + "\n"), 1u) << deck;
  EXPECT_EQ(count(deck, "pair_coeff"), 1u) << deck;
  for (const char* axis : {"x", "y", "z"})
    EXPECT_EQ(count(deck, fmt::format("wall/gran granular {} {}plane 0 ", wall, axis)), 1u) << axis << "\n" << deck;
  EXPECT_EQ(count(deck, "wall/gran"), 3u);
  // Hertz with mindlin and rolling sds; no twisting at mu_t = 0, no limit_damping without no_tension.
  EXPECT_NE(pair.find("hertz "), std::string::npos);
  EXPECT_NE(pair.find(" rolling sds "), std::string::npos);
  EXPECT_EQ(deck.find("twisting"), std::string::npos);
  EXPECT_EQ(deck.find("limit_damping"), std::string::npos);
  for (const char* line : {"read_data spheres.data\n", "comm_modify vel yes\n", "fix integrate all nve/sphere\n",
                           "fix gravity all gravity 9.81 vector 0 0 -1\n", "timestep 1e-06\n", "thermo 50\n",
                           "thermo_modify norm no format float %.17g\n", "run 200\n", "neighbor 0.0001 bin\n"})
    EXPECT_NE(deck.find(line), std::string::npos) << line << deck;
}

TEST(LammpsBenchDeck, RejectsWhatItCannotMap) {
  ManySpheres m = glass_lattice(2, 2, 2, 10, 5);
  m.material.spinning_friction = 0.01;  // twisting between spheres: contact_coefficients has no mapping
  EXPECT_THROW(make_many_spheres_deck(m), std::invalid_argument);
  m = glass_lattice(2, 2, 2, 10, 5);
  m.positions.push_back(m.box_hi + Vec3::Constant(1e-3));
  EXPECT_THROW(make_many_spheres_data(m), std::invalid_argument);
  m = glass_lattice(2, 2, 2, 10, 5);
  m.model = NormalModel::flores;
  EXPECT_THROW(make_many_spheres_deck(m), std::invalid_argument);
  // No gravity: no gravity fix (a zero vector has no direction).
  m = glass_lattice(2, 2, 2, 10, 5);
  m.gravity = Vec3::Zero();
  EXPECT_EQ(make_many_spheres_deck(m).find("gravity"), std::string::npos);
}

TEST(LammpsBenchData, OneLinePerSphereWithDiameterAndDensity) {
  const ManySpheres m = glass_lattice(2, 2, 2, 200, 50);
  std::istringstream in(make_many_spheres_data(m));
  std::string line;
  bool in_atoms = false;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms # sphere", 0) == 0) in_atoms = true;
    else if (in_atoms && !line.empty()) {
      std::istringstream fields(line);
      std::vector<double> row;
      for (double v; fields >> v;) row.push_back(v);
      rows.push_back(row);
    }
  }
  ASSERT_EQ(rows.size(), 8u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 7u);  // id type diameter density x y z
    EXPECT_EQ(rows[k][0], static_cast<double>(k + 1));
    EXPECT_EQ(rows[k][1], 1.0);
    EXPECT_DOUBLE_EQ(rows[k][2], 1e-3);
    EXPECT_DOUBLE_EQ(rows[k][3], 2500.0);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(rows[k][4 + a], m.positions[k][a]);  // shortest round-trip text
  }
}

TEST(LammpsBenchLog, ParsesRowsAndLoopTimeAndNamesTheBadLine) {
  const std::string log =
      "LAMMPS (29 Sep 2021 - Update 2)\n"
      "Step Atoms c_translational c_rotational c_contacts \n"
      "       0        8                    0                    0                    3 \n"
      "WARNING: something harmless (src/somewhere.cpp:1)\n"
      "      50        8 1.5e-09 2.5e-10 2.75 \n"
      "Loop time of 0.0123 on 2 procs for 50 steps with 8 atoms\n"
      "\n"
      "95.3% CPU use with 2 MPI tasks x 1 OpenMP threads\n";
  BenchRun run;
  parse_bench_log(log, run);
  EXPECT_EQ(run.thermo_steps, (std::vector<long>{0, 50}));
  ASSERT_EQ(run.kinetic_energy.size(), 2u);
  EXPECT_DOUBLE_EQ(run.kinetic_energy[1], 1.75e-9);
  EXPECT_EQ(run.contacts_per_particle, (std::vector<double>{3.0, 2.75}));
  EXPECT_DOUBLE_EQ(run.loop_seconds, 0.0123);
  EXPECT_EQ(run.ranks, 2);
  EXPECT_EQ(run.steps, 50);
  EXPECT_EQ(run.atoms, 8);
  EXPECT_DOUBLE_EQ(run.cpu_use_percent, 95.3);
  std::string bad = log;
  bad.replace(bad.find("2.75"), 4, "nan?");
  try {
    parse_bench_log(bad, run);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("log.lammps:5:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_bench_log(log.substr(0, log.find("Loop time")), run), std::runtime_error);
}

TEST(LammpsBenchRun, MissingProgramsAreUnavailable) {
  {
    EnvOverride lmp("DEMCHECK_LMP", "demcheck-no-such-lmp-binary");
    const BenchRun run = run_many_spheres(glass_lattice(2, 2, 2, 10, 5), 1, temp_dir("missing").string(), 10.0);
    EXPECT_EQ(run.status, "unavailable");
    EXPECT_EQ(run.log, "demcheck-no-such-lmp-binary not found in PATH");
  }
  const fs::path dir = temp_dir("missing-mpirun");
  EnvOverride lmp("DEMCHECK_LMP", fake_program(dir, "exit 0").string());
  EnvOverride mpirun("DEMCHECK_MPIRUN", "demcheck-no-such-mpirun");
  const BenchRun run = run_many_spheres(glass_lattice(2, 2, 2, 10, 5), 2, (dir / "work").string(), 10.0);
  EXPECT_EQ(run.status, "unavailable");
  EXPECT_EQ(run.log, "demcheck-no-such-mpirun not found in PATH");
}

TEST(LammpsBenchRun, NonZeroExitFailsNamingTheDeck) {
  const fs::path dir = temp_dir("exit1");
  EnvOverride lmp("DEMCHECK_LMP", fake_program(dir, "echo 'ERROR: broken (fake)'; exit 1").string());
  const BenchRun run = run_many_spheres(glass_lattice(2, 2, 2, 10, 5), 1, (dir / "work").string(), 10.0);
  EXPECT_EQ(run.status, "failed");
  EXPECT_NE(run.log.find("exited with code 1"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("ERROR: broken (fake)"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find((dir / "work" / "in.lammps").string()), std::string::npos) << run.log;
  EXPECT_TRUE(fs::exists(dir / "work" / "in.lammps"));
  EXPECT_TRUE(fs::exists(dir / "work" / "spheres.data"));
}

// A fake lmp that writes a log of the wrong length: the run is not the one asked for.
TEST(LammpsBenchRun, LogOfAnotherRunFails) {
  const fs::path dir = temp_dir("short");
  EnvOverride lmp("DEMCHECK_LMP", fake_program(dir, "printf 'Step Atoms c_translational c_rotational c_contacts\\n"
                                                    "0 8 0 0 3\\n5 8 1 1 3\\nLoop time of 0.1 on 1 procs for 5 "
                                                    "steps with 8 atoms\\n' > log.lammps")
                                         .string());
  const BenchRun run = run_many_spheres(glass_lattice(2, 2, 2, 10, 5), 1, (dir / "work").string(), 10.0);
  EXPECT_EQ(run.status, "failed");
  EXPECT_NE(run.log.find("ran 5 steps"), std::string::npos) << run.log;
}

}  // namespace
}  // namespace demcheck::lammps
