// Filling a container: a seeded random cloud of non-overlapping spheres (random sequential
// addition), and settling under gravity until the kinetic energy falls below a threshold (the
// paper's piling test settles to 1e-9 J before the gate opens; physics.md sec. 8).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

class ParticleSystem;  // particles.h

using demcheck::CloudSpec;  // core/vocabulary.h: the cloud a scenario asks for


struct Cloud {
  std::vector<Vec3> centres;
  std::vector<double> radii;
};

// Random sequential addition: draw a radius, then positions until one overlaps no placed sphere.
// The random numbers are our own (SplitMix64 and Box-Muller), so a seed gives the same cloud with
// any standard library. Throws std::runtime_error naming the sphere when the region is too full.
Cloud random_cloud(const CloudSpec& spec);

struct SettleResult {
  long steps = 0;
  double kinetic_energy = 0.0;  // [J] when it stopped
  bool settled = false;         // below the threshold (else max_steps ran out)
};

// Steps until the kinetic energy is below `threshold` [J] at a check (every `check_every` steps),
// at least `min_steps` so that the cloud has started to fall, and at most `max_steps`.
SettleResult settle(ParticleSystem& system, double threshold, long min_steps, long max_steps, long check_every = 100);

}  // namespace demcheck::solver
