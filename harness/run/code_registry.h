// The registry of reference codes, live and recorded: each is one folder under references/ and one
// entry in code_registry.cpp. Everything that names the codes (the matrix's columns, help texts,
// error messages) reads this list.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/reference.h"

namespace demcheck {

// Every registered code, in column order (the solver, which is not a reference, comes before them).
std::vector<ReferenceCode> registered_codes();

// The live codes (run_group set) and the recorded ones (recorded set), in registry order.
std::vector<ReferenceCode> reference_codes();
std::vector<ReferenceCode> recorded_codes();

// The codes' names, each once, in registry order, joined by ", " ("lammps, yade, bullet, ...").
std::string code_names(bool live_only = false);

}  // namespace demcheck
