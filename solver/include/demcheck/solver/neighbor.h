// Contact detection for many spheres: a grid of cubic cells and a half neighbour list with a skin
// (Verlet 1967; the cell list of Allen & Tildesley ch. 5). A pair within `skin` of touching when the
// list is built cannot touch unseen before one of its spheres has moved skin/2; the owner rebuilds
// the list then.
#pragma once

#include <compare>
#include <vector>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

// A candidate contact: body i against body j, i < j for two spheres, j the plate for a wall.
struct PairKey {
  int i = 0;
  int j = 0;
  auto operator<=>(const PairKey&) const = default;
};

// The spheres to search: body indices (ascending) with their centres and radii (indexed by body).
struct SphereCloud {
  const std::vector<int>* spheres = nullptr;
  const std::vector<Vec3>* positions = nullptr;
  const std::vector<double>* radii = nullptr;
};

// Every sphere pair i < j with |x_j - x_i| < r_i + r_j + skin, sorted by (i, j), through a grid of
// cells no smaller than the largest cutoff 2 r_max + skin. The list does not depend on `threads`:
// each sphere's partners are counted, then written, into its own stretch of the list. Throws
// std::runtime_error for a position that is not finite.
std::vector<PairKey> sphere_pairs_within(const SphereCloud& cloud, double skin, int threads);

// The same list by testing every pair (O(N^2)): the reference of the tests.
std::vector<PairKey> sphere_pairs_brute_force(const SphereCloud& cloud, double skin);

}  // namespace demcheck::solver
