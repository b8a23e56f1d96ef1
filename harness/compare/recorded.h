// Recorded reference output (a code that cannot run here, e.g. Chrono) as rows of the divergence table.
#pragma once

#include <string>
#include <vector>

#include "harness/compare/compare.h"
#include "harness/run/matrix.h"

namespace demcheck {

// Rows of a recorded code (ReferenceCode::recorded set), with the recorded run's variant: each run
// that matches a case of ours is graded against that case's closed form and compared with the
// solver's value; a run that matches none (or differs in a parameter that defines the scenario) is
// reported (status info), never graded. Parameter differences are in the notes.
std::vector<Row> recorded_rows(const ReferenceCode& code, const std::vector<Scenario>& scenarios,
                               const std::vector<std::vector<CodeResults>>& matrix);

}  // namespace demcheck
