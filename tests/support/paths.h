// The source tree's files the tests read. The tests run from the build tree and are never
// installed, so they take the source tree from DEMCHECK_TEST_DATA (the absolute path of tests/data,
// compiled into the test executables only) instead of demcheck's run-time lookup
// (harness/scenario/data_dir.h), which the demcheck executable uses.
#pragma once

#include <filesystem>
#include <string>

#include "harness/scenario/scenario.h"

namespace demcheck::test {

inline std::filesystem::path source_dir() {
  return std::filesystem::path(DEMCHECK_TEST_DATA).parent_path().parent_path();
}

// tests/data
inline std::string test_data_dir() { return DEMCHECK_TEST_DATA; }

// harness/scenarios, and one file in it ("3_normal_impact.toml")
inline std::string bundled_scenario_dir() { return (source_dir() / "harness" / "scenarios").string(); }
inline std::string bundled_scenario(const std::string& file) { return bundled_scenario_dir() + "/" + file; }
inline Scenario load_bundled(const std::string& file) { return load_scenario(bundled_scenario(file)); }

// references/chrono/data
inline std::string chrono_data_dir() { return (source_dir() / "references" / "chrono" / "data").string(); }

}  // namespace demcheck::test
