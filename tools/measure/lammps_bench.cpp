// demcheck_measure_lammps_bench: the many-sphere benchmark deck through the real `lmp` at full
// size, 22 x 22 x 21 = 10,164 glass beads for 2000 steps, on 1 and 2 MPI ranks; prints the deck's
// first 40 lines, then per rank count the loop time, wall time, CPU use, atom-steps per second and
// the kinetic energy and contacts per particle at every thermo step (docs/performance.md).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "demcheck/core/subprocess.h"
#include "demcheck/lammps/bench.h"
#include "demcheck/lammps/lammps.h"
#include "support/glass_lattice.h"

using namespace demcheck;
using namespace demcheck::lammps;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 1) {
    std::cerr << "usage: " << argv[0] << "   (no arguments; DEMCHECK_LMP and DEMCHECK_MPIRUN name the programs)\n";
    return 2;
  }
  if (find_in_path(lmp_program()).empty()) {
    std::cerr << argv[0] << ": " << lmp_program() << " not found in PATH\n";
    return 1;
  }
  const fs::path work = fs::temp_directory_path() / "demcheck-measure-lammps-bench";
  std::cout << "work folder " << work.string() << "\n";
  const ManySpheres m = test::glass_lattice(22, 22, 21, 2000, 200);
  std::istringstream deck(make_many_spheres_deck(m));
  std::string line;
  for (int k = 0; k < 40 && std::getline(deck, line); ++k) std::cout << line << "\n";
  for (int ranks : {1, 2}) {
    const fs::path dir = work / fmt::format("measure-{}", ranks);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const BenchRun run = run_many_spheres(m, ranks, dir.string(), 600.0);
    std::cout << "ranks " << ranks << ": " << run.status << " " << run.log << "\n";
    if (run.status != "ok") continue;
    std::cout << fmt::format("  atoms {} steps {} loop {} s wall {} s CPU use {}%: {:.4g} atom-steps/s\n", run.atoms,
                             run.steps, run.loop_seconds, run.wall_seconds, run.cpu_use_percent,
                             static_cast<double>(run.atoms) * static_cast<double>(run.steps) / run.loop_seconds);
    for (std::size_t k = 0; k < run.thermo_steps.size(); ++k)
      std::cout << fmt::format("  step {:5d}  KE {:.17g} J  contacts/particle {:.17g}\n", run.thermo_steps[k],
                               run.kinetic_energy[k], run.contacts_per_particle[k]);
  }
  return 0;
}
