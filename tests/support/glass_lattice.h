// The many-sphere benchmark's deck for LAMMPS (demcheck/lammps/bench.h): glass beads on a cubic
// lattice in a box, used by the benchmark tests and tools/measure/lammps_bench.cpp.
#pragma once

#include "demcheck/lammps/bench.h"
#include "support/glass_beads.h"

namespace demcheck::test {

constexpr double kLatticeSpacingPerDiameter = 0.999;  // neighbours overlap by 1e-3 d
constexpr double kWallGapPerDiameter = 0.01;          // the walls stand this far off the outer spheres

// nx x ny x nz glass beads (glass_beads.h, named "glass"; d = 1 mm, rho = 2500 kg/m^3) on a cubic
// lattice at spacing 0.999 d, in a box just larger than it, under g = 9.81 m/s^2 along -z; Hertz,
// dt = 1 us, `steps` steps, kinetic energy every `thermo_every`.
inline lammps::ManySpheres glass_lattice(int nx, int ny, int nz, long steps, int thermo_every) {
  lammps::ManySpheres m;
  m.radius = 0.5e-3;
  m.density = 2500.0;
  m.material = glass();
  m.material.name = "glass";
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

}  // namespace demcheck::test
