// The sphere-pair passes at 2 lanes, compiled for SSE2 (CMakeLists.txt sets the target flags).
#include "pair_pass.h"

namespace demcheck::solver {
template void ParticleSystem::pair_contacts<2>(long first, long last);
template void ParticleSystem::pair_resistance<2>(long first, long last);
}  // namespace demcheck::solver
