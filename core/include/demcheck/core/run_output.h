// What a code's run of one case gives back: the trajectory, its warnings and whether it ran.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/given.h"
#include "demcheck/core/trajectory.h"

namespace demcheck {

struct RunOutput {
  Trajectory trajectory;
  std::vector<std::string> warnings;  // e.g. a time step above t_c/15
  std::string status = "ok";          // "ok" | "unavailable" | "failed" (then `log` says why)
  std::string log;                    // the reason, or the paths of the kept log and input
  double wall_seconds = 0.0;          // this case's share of its process's wall time
  // What the code was given for each contact type of the case (given.h): the solver's pair laws, a
  // reference's numbers as it wrote them into its input. Empty when the case never reached the code.
  std::vector<GivenParameter> given;
};

}  // namespace demcheck
