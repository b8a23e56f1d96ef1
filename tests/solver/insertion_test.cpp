// Insertion (a seeded cloud of non-overlapping spheres) and settling under gravity.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "demcheck/solver/insertion.h"
#include "demcheck/solver/particles.h"
#include "support/glass_beads.h"

namespace {

using namespace demcheck;
using namespace demcheck::solver;

CloudSpec beads(long count, std::uint64_t seed) {
  CloudSpec s;
  s.count = count;
  s.lo = demcheck::Vec3(0, 0, 0);
  s.hi = demcheck::Vec3(5e-3, 5e-3, 4e-3);
  s.mean_radius = 0.5e-3;
  s.radius_std = 0.1e-3;     // physics.md sec. 8: d = 1 mm +- 0.2
  s.radius_cutoff = 0.2e-3;
  s.seed = seed;
  return s;
}

TEST(Insertion, CloudIsInsideAndOverlapFreeAndFollowsItsSeed) {
  const Cloud a = random_cloud(beads(25, 3));
  ASSERT_EQ(a.centres.size(), 25u);
  for (std::size_t k = 0; k < a.centres.size(); ++k) {
    EXPECT_LE(std::abs(a.radii[k] - 0.5e-3), 0.2e-3 + 1e-18);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GE(a.centres[k][axis] - a.radii[k], 0.0);
      EXPECT_LE(a.centres[k][axis] + a.radii[k], beads(25, 3).hi[axis]);
    }
    for (std::size_t j = k + 1; j < a.centres.size(); ++j)
      EXPECT_GE((a.centres[j] - a.centres[k]).norm(), a.radii[j] + a.radii[k]) << k << " " << j;
  }
  const Cloud b = random_cloud(beads(25, 3));
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_EQ(a.radii, b.radii);
  EXPECT_NE(random_cloud(beads(25, 4)).centres, a.centres);
}

TEST(Insertion, TooFullARegionIsAnError) {
  CloudSpec s = beads(1000, 1);
  s.max_attempts_per_sphere = 200;
  EXPECT_THROW(random_cloud(s), std::runtime_error);
}

// 40 beads (e = 0.3) dropped into a 5 x 5 mm box come to rest: kinetic energy below the paper's
// 1e-9 J, every bead inside the box.
TEST(Insertion, CloudSettlesBelowTheThreshold) {
  const CloudSpec spec = beads(40, 5);
  const Cloud cloud = random_cloud(spec);
  const Material glass = demcheck::test::glass(0.3);
  std::vector<Body> bodies = demcheck::test::box_walls(spec.lo, spec.hi, glass);
  for (std::size_t k = 0; k < cloud.centres.size(); ++k)
    bodies.push_back(demcheck::test::bead(cloud.centres[k], cloud.radii[k], glass));
  Settings settings;
  settings.model = NormalModel::hertz;
  settings.dt = 2e-6;
  settings.gravity = demcheck::Vec3(0, 0, -9.81);
  ParticleSystem system(bodies, settings, {1, 0.0});
  const SettleResult r = settle(system, 1e-9, 5000, 400000);
  std::cout << "settled after " << r.steps << " steps, KE " << r.kinetic_energy << "\n";
  EXPECT_TRUE(r.settled) << "kinetic energy " << r.kinetic_energy << " J after " << r.steps << " steps";
  EXPECT_LT(r.kinetic_energy, 1e-9);
  for (std::size_t k = 6; k < bodies.size(); ++k) {
    EXPECT_GT(system.position(static_cast<int>(k)).z(), 0.0);
    EXPECT_LT(system.position(static_cast<int>(k)).z(), spec.hi.z());
  }
}

}  // namespace
