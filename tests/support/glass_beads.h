// Bodies for the many-body tests: the glass beads of test 8 (E = 70 MPa, nu = 0.24, e = 0.97,
// mu = 0.16, mu_r = 0.09, rho = 2500), as spheres, plates and a closed box of six plates.
#pragma once

#include <cmath>
#include <vector>

#include "demcheck/solver/pair_law.h"

namespace demcheck::test {

inline Material glass(double restitution = 0.97) {
  Material m;
  m.young = 70e6;
  m.poisson = 0.24;
  m.restitution = restitution;
  m.friction = 0.16;
  m.rolling_friction = 0.09;
  return m;
}

inline solver::Body bead(const Vec3& x, double r, const Material& m) {
  solver::Body b;
  b.shape = Shape::sphere;
  b.material = m;
  b.radius = r;
  b.mass = 2500.0 * 4.0 / 3.0 * M_PI * r * r * r;
  b.position = x;
  return b;
}

inline solver::Body plate(const Vec3& p, const Vec3& n, const Material& m) {
  solver::Body b;
  b.shape = Shape::plate;
  b.material = m;
  b.position = p;
  b.plate_normal = n;
  return b;
}

// The six faces of the box [lo, hi], normals inward.
inline std::vector<solver::Body> box_walls(const Vec3& lo, const Vec3& hi, const Material& m) {
  std::vector<solver::Body> walls;
  const Vec3 normals[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int axis = 0; axis < 3; ++axis) {
    walls.push_back(plate(lo, normals[axis], m));
    walls.push_back(plate(hi, -normals[axis], m));
  }
  return walls;
}

}  // namespace demcheck::test
