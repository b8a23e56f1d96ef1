// The message a scenario text is refused with, for the tests of bad input.
#pragma once

#include <string>

#include "harness/scenario/scenario.h"

namespace demcheck::test {

// The ScenarioError message of parsing `text` as `file`, or "no error".
inline std::string error_of(const std::string& text, const std::string& file = "bad.toml") {
  try {
    parse_scenario(text, file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace demcheck::test
