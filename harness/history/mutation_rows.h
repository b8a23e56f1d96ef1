// The mutation check's score as rows of the divergence table (test "mutation"): one row per defect
// (value 1 if some asserted row of verify caught it, else 0; expected 1) and a score row (caught of
// total). A check that did not run or left no readable summary gives one `failed` row with its log.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/results.h"

namespace demcheck {

// Runs `script --out OUT_DIR/mutation ARGUMENTS...` (tools/mutation-check of a source checkout) and
// reads OUT_DIR/mutation/mutation.json.
std::vector<Row> mutation_rows(const std::string& script, const std::vector<std::string>& arguments,
                               const std::string& out_dir, double timeout_seconds);

}  // namespace demcheck
