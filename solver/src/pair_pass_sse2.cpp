// The contact passes at 2 lanes, compiled for SSE2 (CMakeLists.txt sets the target flags).
#include "pair_pass.h"

namespace demcheck::solver {
template void ParticleSystem::pair_contacts<2, false>(long first, long last);
template void ParticleSystem::pair_contacts<2, true>(long first, long last);
template void ParticleSystem::pair_resistance<2, false>(long first, long last);
template void ParticleSystem::pair_resistance<2, true>(long first, long last);
template void ParticleSystem::integrate_lanes<2>(long block);
}  // namespace demcheck::solver
