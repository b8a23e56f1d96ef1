#include <algorithm>

#include "demcheck/analytic/case_values.h"
#include "stack.h"

namespace demcheck::kinds::stack {

using namespace analytic;

// docs/physics.md sec. 7.1, eqs. 62-64: each contact at the static overlap under the weight above it.
Expectations predict(const Case& c) {
  const BodySpec& plate = plate_of(c);
  const Vec3 up = plate.normal.normalized();
  std::vector<const BodySpec*> column;
  for (const auto& b : c.bodies)
    if (b.shape == Shape::sphere) column.push_back(&b);
  std::stable_sort(column.begin(), column.end(), [&](const BodySpec* a, const BodySpec* b) {
    return a->position.dot(up) < b->position.dot(up);
  });
  const double g = gravity_of(c);
  Expectations out;
  const BodySpec* lower = &plate;
  for (std::size_t k = 0; k < column.size(); ++k) {
    const BodySpec* upper = column[k];
    const Pair p = pair_of(c, *lower, *upper);
    if (p.cohesion_force != 0.0) return {};
    double mass_above = 0.0;  // the upper body and all spheres above it
    for (std::size_t j = k; j < column.size(); ++j) mass_above += column[j]->mass;
    out["overlap_" + lower->name + "_" + upper->name] = {
        static_overlap(c.model, mass_above * g, stiffness_of(c, p)),
        "static overlap under the weight above, k_n of physics.md sec. 2 (physics.md sec. 7.1)"};
    lower = upper;
  }
  out["lateral_drift_max"] = {0.0, "head-on contacts give no lateral force (physics.md sec. 7.1)"};
  out["spin_max"] = {0.0, "head-on contacts give no torque (physics.md sec. 7.1)"};
  out["max_speed_end"] = {0.0, "the stack comes to rest (physics.md sec. 7.1)"};
  return out;
}

}  // namespace demcheck::kinds::stack
