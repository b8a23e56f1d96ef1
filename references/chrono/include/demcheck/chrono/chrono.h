// Chrono's RECORDED output on the two-body tests (references/chrono/data, provenance in its README.md),
// read as the reference column "chrono-recorded". Chrono has no Debian package, so nothing is run here:
// each recorded row becomes one RecordedCase keyed like our own observables (observables.h), matched to
// our scenario's Case, with Chrono's documented defects as notes and every recorded parameter that
// differs from the Case listed. The column-by-column mapping is in data/MAPPING.md and
// docs/references/chrono.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/recorded.h"
#include "demcheck/core/reference.h"

namespace demcheck::chrono {

// results.json "code" of these rows.
inline constexpr const char* kCodeName = "chrono-recorded";


// Reads every *.csv in data_dir (in file-name order; rows in file order). `scenarios` are our loaded
// scenario values: each row is matched to the Case of the same test, sweep value (or the test's single
// case) and model, and the recorded run's parameters are compared with it. Rows without a matching
// Case are returned too, labelled in the scenario's format, with a mismatch saying so.
// Throws std::runtime_error "FILE:LINE: what" for a malformed file.
std::vector<RecordedCase> load_recorded(const std::string& data_dir, const std::vector<Scenario>& scenarios);

// The registry's entry: a recorded code (it runs nothing) whose runs load_recorded reads from data_dir.
ReferenceCode reference_code(const std::string& data_dir);

}  // namespace demcheck::chrono
