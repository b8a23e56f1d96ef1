// Picking cases out of a scenario.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "harness/scenario/scenario.h"

namespace demcheck::test {

// The cases of one model of a scenario, in file order; only those whose label is in `labels` when
// it is not empty.
inline std::vector<Case> cases_of(const Scenario& s, NormalModel model, const std::vector<std::string>& labels = {}) {
  std::vector<Case> g;
  for (const Case& c : s.cases)
    if (c.model == model && (labels.empty() || std::find(labels.begin(), labels.end(), c.label) != labels.end()))
      g.push_back(c);
  return g;
}

}  // namespace demcheck::test
