// The many-sphere throughput benchmark through the real `lmp` (skipped when it is not installed):
// a 2x2x2 lattice of glass beads, serial and on 2 MPI ranks. The deck, the data file and the failure
// handling: lammps_bench_test.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "demcheck/core/subprocess.h"
#include "demcheck/lammps/bench.h"
#include "demcheck/lammps/lammps.h"
#include "support/glass_lattice.h"
#include "support/scratch.h"

namespace demcheck::lammps {
namespace {

namespace fs = std::filesystem;
using test::glass_lattice;

fs::path temp_dir(const std::string& name) { return test::scratch_dir("lammps-bench-test", name); }

bool real_lmp_available() { return std::getenv("DEMCHECK_LMP") == nullptr && !find_in_path("lmp").empty(); }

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
  const BenchRun run = run_many_spheres(glass_lattice(2, 2, 2, 200, 50), 1, temp_dir("real-1").string(), 60.0);
  expect_glass_cube_run(run, 1);
}

TEST(LammpsBenchRun, RealLmpOnTwoRanksGivesTheSameRows) {
  if (!real_lmp_available()) GTEST_SKIP() << "lmp not in PATH";
  if (find_in_path(mpirun_program()).empty()) GTEST_SKIP() << "mpirun not in PATH";
  const ManySpheres m = glass_lattice(2, 2, 2, 200, 50);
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

}  // namespace
}  // namespace demcheck::lammps
