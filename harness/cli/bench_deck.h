// The throughput benchmark's deck (many bodies): glass beads of physics.md sec. 8 on a simple cubic
// lattice at 0.999 d in a closed box, so that every sphere really overlaps its lattice neighbours
// (~6 contacts each; at exactly d LAMMPS would count touching pairs without a force), under
// gravity, Hertz with Mindlin history and rolling friction, dt = 1 us. One value feeds both codes:
// the solver's bodies and the LAMMPS deck (references/lammps/bench.h).
#pragma once

#include <vector>

#include "demcheck/lammps/bench.h"
#include "demcheck/solver/particles.h"

namespace demcheck::bench {

// `particles` beads, the first of a near-cubic lattice (x fastest), in a box whose walls overlap
// the outer spheres as much as a wall would at spacing 0.999 d.
lammps::ManySpheres glass_bead_lattice(long particles, long steps, int thermo_every);

// The same deck as the solver's bodies (six plates first, then the spheres in the deck's order)
// and settings (Hertz, multistep Mindlin history, LAMMPS's Coulomb reset, gravity).
std::vector<solver::Body> solver_bodies(const lammps::ManySpheres& deck);
solver::Settings solver_settings(const lammps::ManySpheres& deck);
constexpr int kPlates = 6;

}  // namespace demcheck::bench
