// What the YADE tests (yade_test.cpp, yade_run_test.cpp) share.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/scenario/scenario.h"
#include "support/paths.h"
#include "support/scratch.h"

namespace demcheck::test {

// A small group: the Hertz head-on impact of test 3 at e = 0.5 and e = 1 (two scenes: damped, undamped).
inline std::vector<Case> small_impact_group(double dt) {
  const Scenario s = load_bundled("3_normal_impact.toml");
  std::vector<Case> group;
  for (const Case& c : s.cases)
    if (c.model == NormalModel::hertz && (c.label == "e=0.500" || c.label == "e=1.000")) group.push_back(c);
  for (Case& c : group) {
    c.dt = dt;
    c.duration = 0.03;  // 2.5 ms of approach, ~20 ms of contact
  }
  return group;
}

inline std::filesystem::path yade_scratch(const std::string& name) { return scratch_dir("yade-test", name); }

}  // namespace demcheck::test
