#include "settling.h"

namespace demcheck::kinds::settling {

// docs/physics.md sec. 8.3: at rest the sum of the forces on the bed is zero, so its container carries
// its whole weight (eq. 91, L = 1); walls that hold keep every sphere inside. The settle time, the
// packing and the coordination number have no closed form (they are compared between codes). The
// friction force of every contact lies in its tangent plane (sec. 3.2, eq. (31)).
Expectations predict(const Case&) {
  return {{"container_load_ratio", {1.0, "at rest the container carries the weight M g (Newton's first law; physics.md sec. 8)"}},
          {"escaped", {0.0, "the container's plates keep every sphere inside"}},
          {"tangential_off_plane_max",
           {0.0, "the friction force lies in the tangent plane: the stored displacement is carried into it each step "
                 "(physics.md eq. (31)) and v_t lies in it"}}};
}

}  // namespace demcheck::kinds::settling
