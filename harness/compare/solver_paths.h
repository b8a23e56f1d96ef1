// The solver's two paths held to each other. The two-body System and the many-body ParticleSystem
// (neighbour list, stored history carried across rebuilds, the W-lane passes) run the same force
// laws and must give the same bits on a two-body case; verify runs every such case through the path
// the matrix did not use and asserts every observable equal (tolerance 0). A defect of one path
// alone (history lost at a rebuild, a pass that drops a term) fails here even where no closed form
// reaches it.
#pragma once

#include <vector>

#include "harness/compare/compare.h"
#include "harness/run/matrix.h"

namespace demcheck {

// Rows with code "solver", variant "many-body" (or "two-body" when `many_body_solver` put the
// many-body path in the matrix's solver column), reference "solver", tol 0 abs, one per observable
// of every case the many-body path can run (no box, no settling bed: that one runs many-body only).
std::vector<Row> solver_path_rows(const std::vector<Scenario>& scenarios,
                                  const std::vector<std::vector<CodeResults>>& matrix, bool many_body_solver,
                                  int threads);

}  // namespace demcheck
