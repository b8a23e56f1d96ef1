// A runner turns a Case into a Trajectory. The solver runner lives here; reference codes add theirs
// under references/<code>/ with the same signature.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/run_output.h"

namespace demcheck {

// Runs the case through demcheck's own solver (solver/): a settling test through the many-body
// path, every other test through the two-body path.
RunOutput run_solver(const Case& c);

// The solver's two paths: System (two to a few bodies, every pair tested every step) and
// ParticleSystem (neighbour list, parallel force loop). A two-body case gives the same numbers
// through both, bit for bit; the many-body path has no box.
enum class SolverPath { two_body, many_body };
RunOutput run_solver(const Case& c, SolverPath path, int threads = 1);
// Whether the many-body path can hold `c`: ParticleSystem has spheres and plates only, and turns
// every sphere (no box, no locked rotation).
bool many_body_path_holds(const Case& c);

// What the solver is given for each contact type of `c` (given.h): its own pair laws
// (solver::make_pair_law), the common definitions being the solver's. Throws what make_pair_law throws.
std::vector<GivenParameter> solver_given(const Case& c);

// Time-step check of physics.md sec. 6.3: dt must not exceed t_c/15 of the stiffest contact.
constexpr double kStepsPerContactTime = 15.0;

}  // namespace demcheck
