// The LAMMPS side of the throughput benchmark: many equal spheres of one material in a closed box of
// six flat walls under gravity, run by Debian's `lmp` (serial or under `mpirun`), timed by LAMMPS's
// own "Loop time", with the kinetic energy and the contact count read back from the thermo rows.
// The contact law is our model through the workaround mapping (mapping.h): the pair and wall
// coefficients are those of contact_coefficients for two equal spheres and for a sphere on a plate.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"  // Material, NormalModel, Vec3 come via solver/types.h

namespace demcheck::lammps {

// Many spheres of one material in a closed box of six flat walls under gravity: the deck of the
// throughput benchmark. All spheres have the same radius (one atom type; the solver side uses the
// same value).
struct ManySpheres {
  std::vector<Vec3> positions;          // sphere centres [m]
  double radius = 0.0;                  // [m]
  double density = 0.0;                 // [kg/m^3]; mass = density 4/3 pi r^3
  Material material;                    // spheres and walls share it (young, poisson, restitution, friction, rolling_friction)
  NormalModel model = NormalModel::hertz;  // hertz (the benchmark) or hooke
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();  // the six walls are the faces of this box [m]
  Vec3 gravity = Vec3::Zero();          // [m/s^2]
  double dt = 1e-6;                     // [s]
  long steps = 0;
  int thermo_every = 100;               // kinetic energy and contact count printed every this many steps
  double skin = 0.0;                    // neighbour skin [m]; 0 = 0.1 x diameter
  // Case's defaults, read by the mapping: v_c of the Hooke stiffness (physics.md eq. (14)) [m/s], and F_n >= 0
  // (`limit_damping`). LAMMPS always resets the Coulomb-clipped spring so that spring plus dashpot
  // give mu |F_n| (CoulombReset::spring_and_dashpot): a solver comparing trajectories should use that.
  double characteristic_velocity = 1.0;
  bool no_tension = false;
};

// The Case whose contacts the deck maps: materials {"bead": m.material}, two equal spheres "sphere_1",
// "sphere_2" (radius, mass density 4/3 pi r^3) and a plate "wall" facing +z; model, dt, gravity,
// characteristic_velocity, no_tension from m. Throws std::invalid_argument for what the deck cannot
// map: Flores, cohesion, spinning friction (twisting between two spheres), a non-positive radius,
// density, dt or thermo_every, negative steps, an empty box, a sphere centre outside the box.
Case many_spheres_case(const ManySpheres& m);

std::string make_many_spheres_deck(const ManySpheres& m);   // in.lammps text; reads "spheres.data"
std::string make_many_spheres_data(const ManySpheres& m);   // LAMMPS data file text (atom_style sphere)

struct BenchRun {
  std::string status;                   // "ok", "unavailable" (lmp or mpirun not in PATH), "failed"
  std::string log;                      // why, plus the paths of the kept deck and log
  int ranks = 1;
  long atoms = 0, steps = 0;
  double loop_seconds = 0.0;            // LAMMPS's own "Loop time of X on N procs for S steps with A atoms"
  double wall_seconds = 0.0;            // the whole process, start-up included
  // LAMMPS's "X% CPU use with N MPI tasks": well below 100 the ranks shared their cores with other
  // processes (OpenMPI busy-waits, so 2 ranks on a loaded 2-core machine ran 2.7x slower than 1),
  // and loop_seconds is not a throughput of this code. 0 when the log has no such line.
  double cpu_use_percent = 0.0;
  std::vector<long> thermo_steps;       // step of each thermo row (0, thermo_every, ..., steps)
  std::vector<double> kinetic_energy;   // translational + rotational [J] at each thermo row
  std::vector<double> contacts_per_particle;  // compute contact/atom averaged over atoms, each row
};

// Writes the deck and data file into work_dir and runs `lmp` (ranks == 1) or
// `mpirun -np ranks lmp` (ranks > 1), with OMP_NUM_THREADS=1, a timeout, and reads the log back.
BenchRun run_many_spheres(const ManySpheres& m, int ranks, const std::string& work_dir, double timeout_seconds);

// Reads the thermo rows and the "Loop time" line of a log.lammps written by the benchmark deck into
// `run` (ranks, atoms and steps from the Loop time line). Throws std::runtime_error naming the line
// ("log.lammps:LINE: ...") on a malformed row, a missing thermo header or a missing Loop time line.
void parse_bench_log(const std::string& text, BenchRun& run);

}  // namespace demcheck::lammps
