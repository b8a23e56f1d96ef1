// The slots' three-component fields (ParticleSystem::Slots: a field an array), one slot's vector in
// or out.
#pragma once

#include <vector>

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver::detail {

inline Vec3 get(const std::vector<double> (&a)[3], long k) { return {a[0][k], a[1][k], a[2][k]}; }
inline void put(std::vector<double> (&a)[3], long k, const Vec3& v) {
  for (int d = 0; d < 3; ++d) a[d][k] = v[d];
}

}  // namespace demcheck::solver::detail
