// The contact passes at 8 lanes, compiled for AVX512 (CMakeLists.txt sets the target flags).
#include "pair_pass.h"

namespace demcheck::solver {
template void ParticleSystem::pair_contacts<8, false>(long first, long last);
template void ParticleSystem::pair_contacts<8, true>(long first, long last);
template void ParticleSystem::pair_resistance<8, false>(long first, long last);
template void ParticleSystem::pair_resistance<8, true>(long first, long last);
template void ParticleSystem::integrate_lanes<8>(long block);
}  // namespace demcheck::solver
