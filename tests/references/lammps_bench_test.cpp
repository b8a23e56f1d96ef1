// The LAMMPS side of the many-sphere throughput benchmark: the deck carries the workaround mapping's
// coefficients, the data file the spheres, failures are reported with fake `lmp` binaries, and the
// real `lmp` (serial and on 2 MPI ranks) runs a 2x2x2 lattice of glass beads.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "../../references/lammps/src/mapping.h"
#include "demcheck/core/subprocess.h"
#include "demcheck/lammps/bench.h"

namespace demcheck::lammps {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kLatticeSpacingPerDiameter = 0.999;  // neighbours overlap by 1e-3 d
constexpr double kWallGapPerDiameter = 0.01;          // the walls stand this far off the outer spheres

// Glass beads (the benchmark's material): d = 1 mm, rho = 2500 kg/m^3, E = 70 MPa, nu = 0.24,
// e = 0.97, mu = 0.16, mu_r = 0.09.
Material glass() {
  Material m;
  m.name = "glass";
  m.young = 70e6;
  m.poisson = 0.24;
  m.restitution = 0.97;
  m.friction = 0.16;
  m.rolling_friction = 0.09;
  return m;
}

// nx x ny x nz glass beads on a cubic lattice at spacing 0.999 d, in a box just larger than it,
// under g = 9.81 m/s^2 along -z.
ManySpheres lattice(int nx, int ny, int nz, long steps, int thermo_every) {
  ManySpheres m;
  m.radius = 0.5e-3;
  m.density = 2500.0;
  m.material = glass();
  m.model = NormalModel::hertz;
  m.gravity = Vec3(0.0, 0.0, -9.81);
  m.dt = 1e-6;
  m.steps = steps;
  m.thermo_every = thermo_every;
  const double d = 2.0 * m.radius, spacing = kLatticeSpacingPerDiameter * d, gap = kWallGapPerDiameter * d;
  const Vec3 first = Vec3::Constant(m.radius + gap);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.positions.push_back(first + spacing * Vec3(i, j, k));
  m.box_lo = Vec3::Zero();
  m.box_hi = first + spacing * Vec3(nx - 1, ny - 1, nz - 1) + Vec3::Constant(m.radius + gap);
  return m;
}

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

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("demcheck-lammps-bench-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Sets an environment variable for the scope of a test.
struct EnvOverride {
  EnvOverride(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
  ~EnvOverride() { ::unsetenv(name_); }
  const char* name_;
};

fs::path fake_program(const fs::path& dir, const std::string& body) {
  const fs::path p = dir / "fake-lmp";
  write_text(p, "#!/bin/sh\n" + body + "\n");
  fs::permissions(p, fs::perms::owner_all);
  return p;
}

bool real_lmp_available() { return std::getenv("DEMCHECK_LMP") == nullptr && !find_in_path("lmp").empty(); }

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(LammpsBenchDeck, CarriesTheMappedPairAndWallCoefficients) {
  const ManySpheres m = lattice(2, 2, 2, 200, 50);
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
  ManySpheres m = lattice(2, 2, 2, 10, 5);
  m.material.spinning_friction = 0.01;  // twisting between spheres: contact_coefficients has no mapping
  EXPECT_THROW(make_many_spheres_deck(m), std::invalid_argument);
  m = lattice(2, 2, 2, 10, 5);
  m.positions.push_back(m.box_hi + Vec3::Constant(1e-3));
  EXPECT_THROW(make_many_spheres_data(m), std::invalid_argument);
  m = lattice(2, 2, 2, 10, 5);
  m.model = NormalModel::flores;
  EXPECT_THROW(make_many_spheres_deck(m), std::invalid_argument);
  // No gravity: no gravity fix (a zero vector has no direction).
  m = lattice(2, 2, 2, 10, 5);
  m.gravity = Vec3::Zero();
  EXPECT_EQ(make_many_spheres_deck(m).find("gravity"), std::string::npos);
}

TEST(LammpsBenchData, OneLinePerSphereWithDiameterAndDensity) {
  const ManySpheres m = lattice(2, 2, 2, 200, 50);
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
    const BenchRun run = run_many_spheres(lattice(2, 2, 2, 10, 5), 1, temp_dir("missing").string(), 10.0);
    EXPECT_EQ(run.status, "unavailable");
    EXPECT_EQ(run.log, "demcheck-no-such-lmp-binary not found in PATH");
  }
  const fs::path dir = temp_dir("missing-mpirun");
  EnvOverride lmp("DEMCHECK_LMP", fake_program(dir, "exit 0").string());
  EnvOverride mpirun("DEMCHECK_MPIRUN", "demcheck-no-such-mpirun");
  const BenchRun run = run_many_spheres(lattice(2, 2, 2, 10, 5), 2, (dir / "work").string(), 10.0);
  EXPECT_EQ(run.status, "unavailable");
  EXPECT_EQ(run.log, "demcheck-no-such-mpirun not found in PATH");
}

TEST(LammpsBenchRun, NonZeroExitFailsNamingTheDeck) {
  const fs::path dir = temp_dir("exit1");
  EnvOverride lmp("DEMCHECK_LMP", fake_program(dir, "echo 'ERROR: broken (fake)'; exit 1").string());
  const BenchRun run = run_many_spheres(lattice(2, 2, 2, 10, 5), 1, (dir / "work").string(), 10.0);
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
  const BenchRun run = run_many_spheres(lattice(2, 2, 2, 10, 5), 1, (dir / "work").string(), 10.0);
  EXPECT_EQ(run.status, "failed");
  EXPECT_NE(run.log.find("ran 5 steps"), std::string::npos) << run.log;
}

// 8 glass beads on a 2x2x2 lattice at 0.999 d: 12 edges in contact, 24 / 8 = 3 contacts each at
// step 0 (face diagonals are 1.41 d apart). 200 steps at 1 us, thermo every 50.
void expect_glass_cube_run(const BenchRun& run, int ranks) {
  ASSERT_EQ(run.status, "ok") << run.log;
  EXPECT_EQ(run.ranks, ranks);
  EXPECT_EQ(run.atoms, 8);
  EXPECT_EQ(run.steps, 200);
  EXPECT_GT(run.loop_seconds, 0.0);
  EXPECT_GE(run.wall_seconds, run.loop_seconds);
  EXPECT_GT(run.cpu_use_percent, 0.0);
  EXPECT_EQ(run.thermo_steps, (std::vector<long>{0, 50, 100, 150, 200}));
  ASSERT_EQ(run.contacts_per_particle.size(), 5u);
  EXPECT_EQ(run.contacts_per_particle[0], 3.0);
  ASSERT_EQ(run.kinetic_energy.size(), 5u);
  EXPECT_EQ(run.kinetic_energy[0], 0.0);  // at rest
  EXPECT_GT(run.kinetic_energy[4], 0.0);  // the overlaps push the beads apart, gravity pulls them down
}

TEST(LammpsBenchRun, RealLmpRunsTheGlassCube) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  const BenchRun run = run_many_spheres(lattice(2, 2, 2, 200, 50), 1, temp_dir("real-1").string(), 60.0);
  expect_glass_cube_run(run, 1);
}

TEST(LammpsBenchRun, RealLmpOnTwoRanksGivesTheSameRows) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  if (find_in_path(mpirun_program()).empty()) GTEST_SKIP() << "mpirun not in PATH";
  const ManySpheres m = lattice(2, 2, 2, 200, 50);
  const BenchRun serial = run_many_spheres(m, 1, temp_dir("real-serial").string(), 60.0);
  const BenchRun parallel = run_many_spheres(m, 2, temp_dir("real-2").string(), 60.0);
  expect_glass_cube_run(parallel, 2);
  ASSERT_EQ(serial.status, "ok") << serial.log;
  // The same physics: only the order of the force sums differs between the decompositions.
  for (std::size_t k = 0; k < serial.kinetic_energy.size(); ++k) {
    EXPECT_NEAR(parallel.kinetic_energy[k], serial.kinetic_energy[k], 1e-9 * serial.kinetic_energy[k]) << k;
    EXPECT_EQ(parallel.contacts_per_particle[k], serial.contacts_per_particle[k]) << k;
  }
}

// The hand measurement of the throughput (slow; --gtest_also_run_disabled_tests): 22 x 22 x 21 =
// 10,164 glass beads, 2000 steps, on 1 and 2 ranks.
TEST(LammpsBenchMeasure, DISABLED_TenThousandGlassBeads) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  const ManySpheres m = lattice(22, 22, 21, 2000, 200);
  std::istringstream deck(make_many_spheres_deck(m));
  std::string line;
  for (int k = 0; k < 40 && std::getline(deck, line); ++k) std::cout << line << "\n";
  for (int ranks : {1, 2}) {
    const BenchRun run = run_many_spheres(m, ranks, temp_dir(fmt::format("measure-{}", ranks)).string(), 600.0);
    std::cout << "ranks " << ranks << ": " << run.status << " " << run.log << "\n";
    if (run.status != "ok") continue;
    std::cout << fmt::format("  atoms {} steps {} loop {} s wall {} s CPU use {}%: {:.4g} atom-steps/s\n", run.atoms,
                             run.steps, run.loop_seconds, run.wall_seconds, run.cpu_use_percent,
                             static_cast<double>(run.atoms) * static_cast<double>(run.steps) / run.loop_seconds);
    for (std::size_t k = 0; k < run.thermo_steps.size(); ++k)
      std::cout << fmt::format("  step {:5d}  KE {:.17g} J  contacts/particle {:.17g}\n", run.thermo_steps[k],
                               run.kinetic_energy[k], run.contacts_per_particle[k]);
  }
}

}  // namespace
}  // namespace demcheck::lammps
