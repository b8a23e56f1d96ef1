// Recorded reference output (Chrono, which cannot run here) as rows of the divergence table.
#pragma once

#include <string>
#include <vector>

#include "demcheck/harness/cross_code.h"

namespace demcheck {

// Rows with code "chrono-recorded" and the recorded run's variant (backend/mode): each recorded value
// against the closed form of the matching case and against the solver's value of that case.
// Parameter mismatches and Chrono's documented defects are in the notes.
std::vector<Row> chrono_recorded_rows(const std::vector<Scenario>& scenarios,
                                      const std::vector<std::vector<CodeResults>>& matrix,
                                      const std::string& data_dir);

}  // namespace demcheck
