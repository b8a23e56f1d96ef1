// The divergence table writers: grading, results.json round trip, markdown layout.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "harness/report/results_io.h"
#include "support/files.h"
#include "support/rows.h"

namespace demcheck {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

using test::make_row;

// A fresh file path under the test temp directory.
std::string temp_path(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / ("demcheck_results_io_" + name)).string();
}

using test::read_text;

TEST(Grade, AbsolutePassAndFail) {
  // |2.5490 - 2.5484| = 6e-4 <= 1e-3: pass; abs_err signed value - expected.
  Row r = make_row("sliding", "v0=5", "distance", 2.5490).expected(2.5484).tol(1e-3, "abs");
  grade(r);
  EXPECT_EQ(r.status, "pass");
  EXPECT_NEAR(r.abs_err, 6e-4, 1e-15);
  EXPECT_NEAR(r.rel_err, 6e-4 / 2.5484, 1e-15);
  // |2.5464 - 2.5484| = 2e-3 > 1e-3: fail, abs_err negative
  r = make_row("sliding", "v0=5", "distance", 2.5464).expected(2.5484).tol(1e-3, "abs");
  grade(r);
  EXPECT_EQ(r.status, "fail");
  EXPECT_NEAR(r.abs_err, -2e-3, 1e-15);
}

TEST(Grade, RelativePassAndFail) {
  // |3.002 - 3| / 3 = 6.67e-4 <= 1e-3: pass
  Row r = make_row("oblique_impact", "phi=70", "omega_out", 3.002).expected(3.0).tol(1e-3, "rel");
  grade(r);
  EXPECT_EQ(r.status, "pass");
  // |3.004 - 3| / 3 = 1.33e-3 > 1e-3: fail
  r = make_row("oblique_impact", "phi=70", "omega_out", 3.004).expected(3.0).tol(1e-3, "rel");
  grade(r);
  EXPECT_EQ(r.status, "fail");
  // Negative expected: relative to |expected|
  r = make_row("cohesion", "g=8", "settled_net_force", -8.004).expected(-8.0).tol(1e-3, "rel");
  grade(r);
  EXPECT_EQ(r.status, "pass");
  EXPECT_NEAR(r.rel_err, -5e-4, 1e-15);
}

TEST(Grade, NaNValueFails) {
  Row r = make_row("normal_impact", "e=0.5", "e_out", nan).expected(0.5).tol(1e-3, "abs");
  grade(r);
  EXPECT_EQ(r.status, "fail");
  EXPECT_TRUE(std::isnan(r.abs_err));
  r = make_row("normal_impact", "e=0.5", "e_out", 0.5).expected(nan).tol(1e-3, "rel");
  grade(r);
  EXPECT_EQ(r.status, "fail");
}

TEST(Grade, NaNToleranceIsInfo) {
  Row r = make_row("normal_impact", "e=0.5", "e_out", 0.47).expected(0.5).tol(nan, "");
  grade(r);
  EXPECT_EQ(r.status, "info");
  EXPECT_NEAR(r.abs_err, -0.03, 1e-15);  // errors are still reported
}

TEST(Grade, RelativeAgainstZero) {
  Row r = make_row("stack", "n=5", "spin_max", 0.0).expected(0.0).tol(1e-9, "rel");
  grade(r);
  EXPECT_EQ(r.status, "pass");
  EXPECT_EQ(r.rel_err, 0.0);
  r = make_row("stack", "n=5", "spin_max", 1e-12).expected(0.0).tol(1e-9, "rel");
  grade(r);
  EXPECT_EQ(r.status, "fail");
  EXPECT_TRUE(std::isnan(r.rel_err));
  r = make_row("stack", "n=5", "spin_max", 1e-12).expected(0.0).tol(1e-9, "abs");
  grade(r);
  EXPECT_EQ(r.status, "pass");
}

TEST(Grade, LeavesUnavailableAndFailedAlone) {
  for (const char* status : {"unavailable", "failed"}) {
    Row r = make_row("rolling", "", "stop_time", nan).expected(0.5097).tol(1e-3, "abs");
    r.status = status;
    r.abs_err = nan;
    grade(r);
    EXPECT_EQ(r.status, status);
    EXPECT_TRUE(std::isnan(r.abs_err));
  }
}

TEST(Grade, UnknownToleranceKindThrows) {
  Row r = make_row("rolling", "", "stop_time", 0.5).expected(0.5097).tol(1e-3, "percent");
  EXPECT_THROW(grade(r), std::invalid_argument);
}

TEST(ResultsJson, KeyNamesExactly) {
  const nlohmann::json j = to_json(make_row("sliding", "v0=5", "distance", 1).expected(2).tol(3, "abs"));
  const std::vector<std::string> keys = {"test", "case", "model", "code", "metric",
                                         "value", "expected", "reference", "abs_err", "rel_err",
                                         "tol", "tol_kind", "status", "note", "variant"};
  EXPECT_EQ(j.size(), keys.size());
  for (const auto& k : keys) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.at("case"), "v0=5");
}

TEST(ResultsJson, RoundTripWithNaNAsNull) {
  Row a = make_row("normal_impact", "e=0.30", "e_out", 0.1 + 0.2).expected(1.0 / 3.0).tol(1e-3, "abs");
  grade(a);
  a.note = "pipes | and \"quotes\"";
  Row b = make_row("normal_impact", "e=0.31", "e_out", nan).expected(0.31).tol(nan, "");
  b.abs_err = nan;
  b.rel_err = nan;
  b.status = "unavailable";
  const std::string path = temp_path("roundtrip.json");
  write_results_json({a, b}, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  const nlohmann::json raw = nlohmann::json::parse(read_text(path));
  ASSERT_TRUE(raw.is_array());
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_TRUE(raw[1].at("value").is_null());
  EXPECT_TRUE(raw[1].at("tol").is_null());
  // The file lists the keys in the documented order.
  const auto ordered = nlohmann::ordered_json::parse(read_text(path));
  std::vector<std::string> order;
  for (const auto& item : ordered[0].items()) order.push_back(item.key());
  EXPECT_EQ(order, (std::vector<std::string>{"test", "case", "model", "code", "metric", "value",
                                             "expected", "reference", "abs_err", "rel_err", "tol",
                                             "tol_kind", "status", "note", "variant"}));

  const std::vector<Row> back = read_results_json(path);
  ASSERT_EQ(back.size(), 2u);
  // Full precision: 0.1 + 0.2 = 0.30000000000000004 reads back bit for bit.
  EXPECT_EQ(back[0].value, a.value);
  EXPECT_EQ(back[0].expected, a.expected);
  EXPECT_EQ(back[0].abs_err, a.abs_err);
  EXPECT_EQ(back[0].rel_err, a.rel_err);
  EXPECT_EQ(back[0].tol, a.tol);
  EXPECT_EQ(back[0].case_label, a.case_label);
  EXPECT_EQ(back[0].note, a.note);
  EXPECT_EQ(back[0].status, "fail");  // |0.3 - 1/3| = 0.033 > 1e-3
  EXPECT_TRUE(std::isnan(back[1].value));
  EXPECT_TRUE(std::isnan(back[1].tol));
  EXPECT_EQ(back[1].expected, 0.31);
  EXPECT_EQ(back[1].status, "unavailable");
  std::filesystem::remove(path);
}

TEST(ResultsJson, MissingKeysReadAsDefaults) {
  const Row r = row_from_json(nlohmann::json{{"test", "sliding"}, {"value", 1.5}});
  EXPECT_EQ(r.test, "sliding");
  EXPECT_EQ(r.value, 1.5);
  EXPECT_TRUE(std::isnan(r.expected));
  EXPECT_EQ(r.note, "");
}

TEST(ResultsMarkdown, OneSectionPerTestEveryRowOnce) {
  std::vector<Row> rows = {
      make_row("normal_impact", "e=0.10", "e_out", 0.1001).expected(0.1).tol(1e-3, "abs"),
      make_row("sliding", "v0=5", "distance", 2.5).expected(2.5484).tol(1e-3, "abs"),
      make_row("normal_impact", "e=0.20", "e_out", 0.2001).expected(0.2).tol(nan, ""),
      make_row("oblique_impact", "phi=70", "omega_out", 3.0001).expected(3.0).tol(1e-3, "rel"),
  };
  for (auto& r : rows) grade(r);
  rows[1].note = "a | b";
  const std::string path = temp_path("table.md");
  write_results_md(rows, path, "# demcheck results");
  const std::string md = read_text(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(md.rfind("# demcheck results", 0), 0u);

  // Sections: the summary, then one per test in first-appearance order.
  std::vector<std::string> sections;
  std::istringstream lines(md);
  std::string line;
  std::vector<std::string> table_lines;
  while (std::getline(lines, line)) {
    if (line.rfind("## ", 0) == 0) sections.push_back(line.substr(3));
    else if (line.rfind("| ", 0) == 0) table_lines.push_back(line);
  }
  EXPECT_EQ(sections,
            (std::vector<std::string>{"Summary", "normal_impact", "sliding", "oblique_impact"}));
  // Every row exactly once: its case label and metric appear on exactly one table line.
  for (const Row& r : rows) {
    int hits = 0;
    for (const auto& l : table_lines)
      if (l.find("| " + r.case_label + " | hertz | solver | " + r.metric + " |") == 0) ++hits;
    EXPECT_EQ(hits, 1) << r.case_label;
  }
  // 6 significant digits, escaped pipes, summary counts.
  EXPECT_NE(md.find("| 2.5484 |"), std::string::npos);
  EXPECT_NE(md.find("| 0.1001 |"), std::string::npos);
  EXPECT_NE(md.find("a \\| b"), std::string::npos);
  EXPECT_NE(md.find("| normal_impact | 1 | 0 | 1 | 0 | 0 | 2 |"), std::string::npos);
  EXPECT_NE(md.find("| sliding | 0 | 1 | 0 | 0 | 0 | 1 |"), std::string::npos);
  EXPECT_NE(md.find("| **all** | 2 | 1 | 1 | 0 | 0 | 4 |"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(ResultsMarkdown, UnwritablePathThrows) {
  EXPECT_THROW(write_results_md({}, "/nonexistent-dir/x.md", ""), std::runtime_error);
  EXPECT_THROW(write_results_json({}, "/nonexistent-dir/x.json"), std::runtime_error);
}

}  // namespace
}  // namespace demcheck
