// The contact passes at 4 lanes, compiled for AVX2 (CMakeLists.txt sets the target flags).
#include "pair_pass.h"

namespace demcheck::solver {
template void ParticleSystem::pair_contacts<4, false>(long first, long last);
template void ParticleSystem::pair_contacts<4, true>(long first, long last);
template void ParticleSystem::pair_resistance<4, false>(long first, long last);
template void ParticleSystem::pair_resistance<4, true>(long first, long last);
template void ParticleSystem::integrate_lanes<4>(long block);
}  // namespace demcheck::solver
