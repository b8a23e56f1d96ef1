// Observables extracted from a trajectory, the same way for every code (ARCHITECTURE: a difference
// in a table is a difference in physics, not in post-processing). Nothing here simulates.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/trajectory.h"

namespace demcheck {

struct Observables {
  std::map<std::string, double> values;       // metric -> value (NaN: could not be measured)
  std::map<std::string, std::string> notes;   // metric -> how it was measured, or why it is NaN
};

// Per-case metrics of the case's kind (its folder harness/kinds/<kind>/ lists them); none for a
// trajectory of fewer than two frames or an unregistered kind.
Observables extract_observables(const Case& c, const Trajectory& t);

// Metrics over one model's sweep (the cases of one model, in any order, with their observables), for
// a kind that has them.
Observables extract_sweep_observables(const std::vector<const Case*>& cases,
                                      const std::vector<const Observables*>& per_case);

}  // namespace demcheck
