// What the report tests (report_test.cpp, report_plots_test.cpp) share: the hand-made fixture
// tests/data/report/ (the layout of docs/report-data.md) and reading what the report wrote.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "harness/report/report_data.h"
#include "harness/report/results_io.h"
#include "support/files.h"
#include "support/paths.h"

namespace demcheck::test {

inline const std::filesystem::path kFixture = std::filesystem::path(test_data_dir()) / "report";
inline constexpr const char* kSystemPython = "/usr/bin/python3";
inline const std::vector<std::string> kFixtureTests = {"stack",   "cohesion", "normal_impact", "oblique_impact",
                                                       "sliding", "rolling",  "spinning"};

inline std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

// A fresh copy of the fixture in a folder of this test's own, removed when the test ends (also
// when an ASSERT stops it early).
class FixtureCopy {
 public:
  FixtureCopy() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() / ("demcheck_report_" + std::to_string(::getpid()) + "_" +
                                                     test->test_suite_name() + "_" + test->name());
    std::filesystem::remove_all(path);
    std::filesystem::copy(kFixture, path, std::filesystem::copy_options::recursive);
    // What each test's pictures draw, as the registry of kinds declares it (data/plots.json).
    std::vector<Scenario> scenarios;
    for (const std::string& t : kFixtureTests) {
      Scenario s;
      s.test = t;
      s.kind = TestKind{t};
      scenarios.push_back(s);
    }
    write_plot_specs(scenarios, path.string());
  }
  ~FixtureCopy() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::filesystem::path path;
};

inline std::vector<Row> fixture_rows() { return read_results_json((kFixture / "results.json").string()); }

inline RunInfo fixture_run_info() {
  return run_info_from_json(nlohmann::json::parse(read_text(kFixture / "run.json")));
}

// Every <img src="..."> of the page.
inline std::vector<std::string> image_sources(const std::string& html) {
  std::vector<std::string> sources;
  const std::regex img("<img src=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    sources.push_back((*it)[1]);
  return sources;
}

}  // namespace demcheck::test
