// What a code's run of one case gives back: the trajectory, its warnings and whether it ran.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/trajectory.h"

namespace demcheck {

struct RunOutput {
  Trajectory trajectory;
  std::vector<std::string> warnings;  // e.g. a time step above t_c/15
  std::string status = "ok";          // "ok" | "unavailable" | "failed" (then `log` says why)
  std::string log;                    // the reason, or the paths of the kept log and input
  double wall_seconds = 0.0;          // this case's share of its process's wall time
};

}  // namespace demcheck
