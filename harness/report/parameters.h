// What every code was given (given.h), per scenario, case, model and code: parameters.json in the
// report folder (docs/report-data.md) and one side-by-side table per scenario and model in
// results.md and index.html, each code's normalised value marked where it differs from the solver's.
// Nothing here computes physics: the values come from the codes' RunOutput::given.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "demcheck/core/given.h"
#include "demcheck/core/recorded.h"
#include "harness/run/matrix.h"

namespace demcheck {

struct ParameterEntry {
  std::string test;          // the scenario's [test] name
  std::string scenario;      // the scenario file's name, e.g. "3_normal_impact.toml"
  std::string case_label;    // the case
  std::string model;         // "hooke" | "hertz" | "flores"
  std::string code;          // "solver", "lammps", ...
  std::string variant;       // "" or e.g. "naive"
  std::vector<GivenParameter> given;
};

// A recorded code's runs (ReferenceCode::recorded), by the code's name.
struct RecordedGiven {
  std::string code;
  std::vector<RecordedCase> cases;
};

// Every (scenario, case, code) whose run carries a `given` list, in scenario, case and code order;
// after the live codes of a case, the recorded runs of that case (test, label and model).
std::vector<ParameterEntry> collect_parameters(const std::vector<Scenario>& scenarios,
                                               const std::vector<std::vector<CodeResults>>& matrix,
                                               const std::vector<RecordedGiven>& recorded = {});

nlohmann::json parameters_to_json(const std::vector<ParameterEntry>& entries);
// The inverse of parameters_to_json. Throws nlohmann::json::exception on a wrong type.
std::vector<ParameterEntry> parameters_from_json(const nlohmann::json& j);

// DIR/parameters.json, written atomically.
void write_parameters_json(const std::vector<ParameterEntry>& entries, const std::string& dir);
// DIR/parameters.json read back; empty when the file is not there (a re-rendered stored run).
std::vector<ParameterEntry> read_parameters_json(const std::string& dir);

// A code's normalised value differs from the solver's by more than this relative amount: marked.
// 1e-6 is far above the round-off of a reference's own arithmetic (its inputs are computed apart
// from the solver's, ~1e-15 relative) and far below any difference of definition or default.
constexpr double kGivenRelativeTolerance = 1e-6;

// |value - solver| > kGivenRelativeTolerance max(|value|, |solver|). A NaN on either side is not a
// difference: there is nothing to compare (a code without that parameter).
bool differs_from_solver(double value, double solver);

// One table per scenario and model (the first case's values; every code's normalised value, marked
// where it differs from the solver's), and below it every (code, contact, parameter) that differs in
// any case of the scenario, with the largest relative difference.
std::string parameters_markdown(const std::vector<ParameterEntry>& entries);
std::string parameters_html(const std::vector<ParameterEntry>& entries);

}  // namespace demcheck
