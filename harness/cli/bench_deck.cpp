#include "harness/cli/bench_deck.h"

#include <cmath>

namespace demcheck::bench {

namespace {

constexpr double kDiameter = 1e-3;         // [m] physics.md sec. 8
constexpr double kDensity = 2500.0;        // [kg/m^3]
constexpr double kSpacing = 0.999;         // lattice spacing / d
constexpr double kPi = 3.14159265358979323846;

}  // namespace

lammps::ManySpheres glass_bead_lattice(long particles, long steps, int thermo_every) {
  lammps::ManySpheres m;
  m.radius = 0.5 * kDiameter;
  m.density = kDensity;
  m.material.name = "glass";
  m.material.young = 70e6;
  m.material.poisson = 0.24;
  m.material.restitution = 0.97;
  m.material.friction = 0.16;
  m.material.rolling_friction = 0.09;
  m.model = NormalModel::hertz;
  m.gravity = Vec3(0.0, 0.0, -9.81);
  m.dt = 1e-6;
  m.steps = steps;
  m.thermo_every = thermo_every;
  const long side = std::max(1L, std::lround(std::ceil(std::cbrt(static_cast<double>(particles)))));
  const long layers = (particles + side * side - 1) / (side * side);
  const double spacing = kSpacing * kDiameter;
  const double inset = 0.5 * spacing;  // the walls overlap the outer spheres by r - s/2
  for (long k = 0; k < particles; ++k) {
    const long ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    m.positions.emplace_back(inset + ix * spacing, inset + iy * spacing, inset + iz * spacing);
  }
  m.box_lo = Vec3::Zero();
  // the top wall sits a diameter above the highest full layer's top, clear of the spheres
  m.box_hi = Vec3(2.0 * inset + (side - 1) * spacing, 2.0 * inset + (side - 1) * spacing,
                  2.0 * inset + (layers - 1) * spacing + kDiameter);
  return m;
}

std::vector<solver::Body> solver_bodies(const lammps::ManySpheres& deck) {
  std::vector<solver::Body> bodies;
  const Vec3 normals[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      solver::Body p;
      p.name = "wall";
      p.shape = Shape::plate;
      p.motion = Motion::fixed;
      p.material = deck.material;
      p.position = side == 0 ? deck.box_lo : deck.box_hi;
      p.plate_normal = side == 0 ? normals[axis] : Vec3(-normals[axis]);
      bodies.push_back(p);
    }
  const double mass = deck.density * 4.0 / 3.0 * kPi * deck.radius * deck.radius * deck.radius;
  for (const Vec3& x : deck.positions) {
    solver::Body b;
    b.name = "bead";
    b.material = deck.material;
    b.radius = deck.radius;
    b.mass = mass;
    b.position = x;
    bodies.push_back(b);
  }
  return bodies;
}

solver::Settings solver_settings(const lammps::ManySpheres& deck) {
  solver::Settings s;
  s.model = deck.model;
  s.tangential = TangentialMode::multistep;
  s.coulomb_reset = CoulombReset::spring_and_dashpot;  // what LAMMPS does (lammps.cpp case_warnings)
  s.no_tension = deck.no_tension;
  s.characteristic_velocity = deck.characteristic_velocity;
  s.dt = deck.dt;
  s.gravity = deck.gravity;
  return s;
}

}  // namespace demcheck::bench
