#include "demcheck/solver/neighbor.h"

#include "parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace demcheck::solver {

namespace {

// Cells per sphere at most: a sparse cloud (two bodies 1 km apart) gets larger cells, not a huge grid.
constexpr double kMaxCellsPerSphere = 8.0;
constexpr double kMinCells = 64.0;

struct Grid {
  Vec3 origin = Vec3::Zero();
  double cell = 1.0;
  std::array<long, 3> dims{1, 1, 1};

  std::array<long, 3> coordinates(const Vec3& x) const {
    std::array<long, 3> c{};
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<long>(std::floor((x[a] - origin[a]) / cell)), 0L, dims[a] - 1);
    return c;
  }
  long index(const std::array<long, 3>& c) const { return (c[2] * dims[1] + c[1]) * dims[0] + c[0]; }
  long count() const { return dims[0] * dims[1] * dims[2]; }
};

Grid make_grid(const SphereCloud& cloud, double cutoff) {
  Grid g;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (int s : *cloud.spheres) {
    if (!(*cloud.positions)[s].allFinite() || !std::isfinite((*cloud.radii)[s]))
      throw std::runtime_error("neighbour search: the position or radius of body " + std::to_string(s) +
                               " is not finite (the run diverged)");
    lo = lo.cwiseMin((*cloud.positions)[s]);
    hi = hi.cwiseMax((*cloud.positions)[s]);
  }
  g.origin = lo;
  g.cell = cutoff;
  const double limit = std::max(kMinCells, kMaxCellsPerSphere * static_cast<double>(cloud.spheres->size()));
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      g.dims[a] = static_cast<long>(std::floor((hi[a] - lo[a]) / g.cell)) + 1;
      cells *= static_cast<double>(g.dims[a]);
    }
    if (cells <= limit) return g;
    g.cell *= std::cbrt(cells / limit) * 1.01;
  }
}

}  // namespace

std::vector<PairKey> sphere_pairs_within(const SphereCloud& cloud, double skin, int threads) {
  const std::vector<int>& spheres = *cloud.spheres;
  const std::vector<Vec3>& x = *cloud.positions;
  const std::vector<double>& r = *cloud.radii;
  const long n = static_cast<long>(spheres.size());
  if (n < 2) return {};
  double largest = 0.0;
  for (int s : spheres) largest = std::max(largest, r[s]);
  const Grid grid = make_grid(cloud, 2.0 * largest + skin);

  // Spheres by cell (counting sort; within a cell in ascending body index).
  std::vector<long> cell_of(n);
  std::vector<long> start(grid.count() + 1, 0);
  for (long k = 0; k < n; ++k) {
    cell_of[k] = grid.index(grid.coordinates(x[spheres[k]]));
    ++start[cell_of[k] + 1];
  }
  for (long c = 0; c < grid.count(); ++c) start[c + 1] += start[c];
  std::vector<long> fill(start.begin(), start.end() - 1);
  std::vector<int> members(n);
  for (long k = 0; k < n; ++k) members[fill[cell_of[k]]++] = static_cast<int>(k);

  // Partners j > i of sphere k: counted in a first pass, written in a second into k's own stretch.
  auto visit = [&](long k, auto&& take) {
    const int bi = spheres[k];
    const std::array<long, 3> c = grid.coordinates(x[bi]);
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const std::array<long, 3> o{c[0] + dx, c[1] + dy, c[2] + dz};
          if (o[0] < 0 || o[1] < 0 || o[2] < 0 || o[0] >= grid.dims[0] || o[1] >= grid.dims[1] ||
              o[2] >= grid.dims[2])
            continue;
          const long cell = grid.index(o);
          for (long m = start[cell]; m < start[cell + 1]; ++m) {
            const int bj = spheres[members[m]];
            if (bj <= bi) continue;
            const double cutoff = r[bi] + r[bj] + skin;
            if ((x[bj] - x[bi]).squaredNorm() < cutoff * cutoff) take(bj);
          }
        }
  };
  std::vector<long> offset(n + 1, 0);
  detail::parallel_for(n, threads, [&](long k) {
    long count = 0;
    visit(k, [&](int) { ++count; });
    offset[k + 1] = count;
  });
  for (long k = 0; k < n; ++k) offset[k + 1] += offset[k];
  std::vector<PairKey> pairs(offset[n]);
  detail::parallel_for(n, threads, [&](long k) {
    long at = offset[k];
    visit(k, [&](int bj) { pairs[at++] = {spheres[k], bj}; });
    std::sort(pairs.begin() + offset[k], pairs.begin() + offset[k + 1]);
  });
  // spheres ascend, so the stretches are in order of i already
  return pairs;
}

std::vector<PairKey> sphere_pairs_brute_force(const SphereCloud& cloud, double skin) {
  const std::vector<int>& spheres = *cloud.spheres;
  std::vector<PairKey> pairs;
  for (std::size_t a = 0; a < spheres.size(); ++a)
    for (std::size_t b = a + 1; b < spheres.size(); ++b) {
      const int i = spheres[a], j = spheres[b];
      const double cutoff = (*cloud.radii)[i] + (*cloud.radii)[j] + skin;
      if (((*cloud.positions)[j] - (*cloud.positions)[i]).squaredNorm() < cutoff * cutoff)
        pairs.push_back({std::min(i, j), std::max(i, j)});
    }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace demcheck::solver
