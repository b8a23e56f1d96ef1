#include "settling.h"

namespace demcheck::kinds::settling {

// docs/physics.md sec. 8.3: at rest the sum of the forces on the bed is zero, so its container carries
// its whole weight (eq. 91, L = 1); walls that hold keep every sphere inside. The settle time, the
// packing and the coordination number have no closed form (they are compared between codes).
Expectations predict(const Case&) {
  return {{"container_load_ratio", {1.0, "at rest the container carries the weight M g (Newton's first law; physics.md sec. 8)"}},
          {"escaped", {0.0, "the container's plates keep every sphere inside"}}};
}

}  // namespace demcheck::kinds::settling
