// Scenario files (TOML, written by people) -> the validated Scenario value of case.h.
// The file format, every key with its unit, default and range, and the sweep rules are documented in
// docs/scenarios.md. Nothing is simulated or written here.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "demcheck/core/case.h"

namespace demcheck {

// Any problem with a scenario file. what() is "FILE:LINE: KEY: what was expected", e.g.
// "scenarios/impact.toml:12: bodies.ball.radius: expected a number > 0, got -0.5".
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ScenarioOptions {
  bool nightly = false;  // add the sweep's nightly_ranges (finer sweeps of `demcheck nightly`)
};

// Reads and validates the whole file, expands models x sweep values into cases (model-major).
Scenario load_scenario(const std::string& path, const ScenarioOptions& options = {});

// The same from text; `source_name` is the FILE of messages and Case::source_file.
Scenario parse_scenario(std::string_view toml_text, const std::string& source_name,
                        const ScenarioOptions& options = {});

}  // namespace demcheck
