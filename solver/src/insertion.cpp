#include "demcheck/solver/insertion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "demcheck/solver/neighbor.h"
#include "demcheck/solver/particles.h"

namespace demcheck::solver {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a fixed sequence for a seed on every platform.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {  // Box-Muller
    constexpr double kTwoPi = 6.28318530717958647692;
    const double u = 1.0 - uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(kTwoPi * uniform());
  }
};

}  // namespace

Cloud random_cloud(const CloudSpec& spec) {
  Random random{spec.seed};
  Cloud cloud;
  const double largest = spec.mean_radius + std::abs(spec.radius_cutoff);
  // Placed spheres by cell (cells of the largest diameter: a new sphere checks 27 cells).
  const double cell = 2.0 * largest;
  long dims[3];
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1L, static_cast<long>(std::ceil((spec.hi[a] - spec.lo[a]) / cell)));
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  auto coordinate = [&](const Vec3& x, int a) {
    return std::clamp(static_cast<long>(std::floor((x[a] - spec.lo[a]) / cell)), 0L, dims[a] - 1);
  };
  for (long k = 0; k < spec.count; ++k) {
    double r = spec.mean_radius;
    if (spec.radius_std > 0.0)
      do r = spec.mean_radius + spec.radius_std * random.normal();
      while (std::abs(r - spec.mean_radius) > spec.radius_cutoff || r <= 0.0);
    bool placed = false;
    for (long attempt = 0; attempt < spec.max_attempts_per_sphere && !placed; ++attempt) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) x[a] = spec.lo[a] + r + (spec.hi[a] - spec.lo[a] - 2.0 * r) * random.uniform();
      bool free = true;
      const long c[3] = {coordinate(x, 0), coordinate(x, 1), coordinate(x, 2)};
      for (long dz = -1; dz <= 1 && free; ++dz)
        for (long dy = -1; dy <= 1 && free; ++dy)
          for (long dx = -1; dx <= 1 && free; ++dx) {
            const long o[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
            if (o[0] < 0 || o[1] < 0 || o[2] < 0 || o[0] >= dims[0] || o[1] >= dims[1] || o[2] >= dims[2]) continue;
            for (int other : cells[(o[2] * dims[1] + o[1]) * dims[0] + o[0]]) {
              const double reach = r + cloud.radii[other];
              if ((cloud.centres[other] - x).squaredNorm() < reach * reach) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      cells[(c[2] * dims[1] + c[1]) * dims[0] + c[0]].push_back(static_cast<int>(cloud.centres.size()));
      cloud.centres.push_back(x);
      cloud.radii.push_back(r);
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("random_cloud: no room for sphere " + std::to_string(k + 1) + " of " +
                               std::to_string(spec.count) + " after " + std::to_string(spec.max_attempts_per_sphere) +
                               " attempts: the region is too full");
  }
  return cloud;
}

SettleResult settle(ParticleSystem& system, double threshold, long min_steps, long max_steps, long check_every) {
  SettleResult r;
  while (r.steps < max_steps) {
    system.step();
    ++r.steps;
    if (r.steps >= min_steps && r.steps % check_every == 0) {
      r.kinetic_energy = system.kinetic_energy();
      if (r.kinetic_energy < threshold) {
        r.settled = true;
        return r;
      }
    }
  }
  r.kinetic_energy = system.kinetic_energy();
  return r;
}

}  // namespace demcheck::solver
