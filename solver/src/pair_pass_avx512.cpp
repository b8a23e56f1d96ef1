// The sphere-pair passes at 8 lanes, compiled for AVX512 (CMakeLists.txt sets the target flags).
#include "pair_pass.h"

namespace demcheck::solver {
template void ParticleSystem::pair_contacts<8>(long first, long last);
template void ParticleSystem::pair_resistance<8>(long first, long last);
}  // namespace demcheck::solver
