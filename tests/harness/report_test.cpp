// The report: junit.xml and index.html from the hand-made fixture tests/data/report/ (the layout of
// docs/report-data.md), and what the page says when the pictures cannot be drawn. The pictures drawn
// by reports/plot.py: report_plots_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "demcheck/core/subprocess.h"
#include "harness/report/report.h"
#include "harness/report/report_data.h"
#include "harness/report/results_io.h"
#include "report_fixture.h"
#include "support/scratch.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;

using test::count;
using test::FixtureCopy;
using test::fixture_rows;
using test::fixture_run_info;
using test::image_sources;
using test::kFixtureTests;
using test::kSystemPython;
using test::read_text;
using test::ScopedEnvironment;

// Tags balance, every '&' starts an entity, no '<' inside a tag: enough to catch unescaped text.
// Returns "" when well formed, else the first problem.
std::string markup_problem(const std::string& xml) {
  std::vector<std::string> open;
  const std::regex entity("^&(amp|lt|gt|quot|apos|#[0-9]+);");
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '&') {
      if (!std::regex_search(xml.substr(i, 8), entity)) return "bare & at " + std::to_string(i);
    } else if (xml[i] == '>') {
      return "bare > at " + std::to_string(i);
    } else if (xml[i] == '<') {
      const std::size_t end = xml.find('>', i);
      if (end == std::string::npos) return "unclosed tag at " + std::to_string(i);
      const std::string tag = xml.substr(i + 1, end - i - 1);
      if (tag.find('<') != std::string::npos) return "< inside a tag at " + std::to_string(i);
      for (std::size_t k = 0; k < tag.size(); ++k)
        if (tag[k] == '&' && !std::regex_search(tag.substr(k, 8), entity)) return "bare & in a tag at " + std::to_string(i);
      if (tag.front() == '?') {
        // the declaration
      } else if (tag.front() == '/') {
        if (open.empty() || open.back() != tag.substr(1)) return "unbalanced </" + tag.substr(1) + ">";
        open.pop_back();
      } else if (tag.back() != '/') {
        open.push_back(tag.substr(0, tag.find_first_of(" \n")));
      }
      i = end;
    }
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

std::map<std::string, int> status_counts(const std::vector<Row>& rows) {
  std::map<std::string, int> counts;
  for (const Row& r : rows) ++counts[r.status];
  return counts;
}

// The fixture covers what the report must handle.
TEST(ReportFixture, CoversEveryStatusTestAndSpecialCharacters) {
  const std::vector<Row> rows = fixture_rows();
  const std::map<std::string, int> counts = status_counts(rows);
  for (const char* status : {"pass", "fail", "info", "expected_divergence", "unavailable", "failed"})
    EXPECT_GT(counts.count(status), 0u) << status;
  std::set<std::string> tests, labels;
  bool special = false;
  for (const Row& r : rows) {
    tests.insert(r.test);
    labels.insert(code_label(r.code, r.variant));
    special = special || (r.note.find('<') != std::string::npos && r.note.find('&') != std::string::npos &&
                          r.note.find('"') != std::string::npos && r.note.find("\xCE\xB4") != std::string::npos);
  }
  for (const std::string& t : kFixtureTests) EXPECT_TRUE(tests.count(t)) << t;
  EXPECT_TRUE(labels.count("lammps (naive)"));
  EXPECT_TRUE(special) << "no note with < & \" and δ";
}

TEST(ReportJunit, EscapeMarkup) {
  EXPECT_EQ(escape_markup("a<b>&\"c'\xCE\xB4"), "a&lt;b&gt;&amp;&quot;c&#39;\xCE\xB4");
  EXPECT_EQ(escape_markup("tab\tnl\n"), "tab\tnl\n");
  EXPECT_EQ(escape_markup(std::string("x\x01y")), "x\xEF\xBF\xBDy");   // XML 1.0 forbids U+0001
  EXPECT_EQ(escape_markup("\xFF"), "\xEF\xBF\xBD");                     // not UTF-8
  EXPECT_EQ(escape_markup("\xCE"), "\xEF\xBF\xBD");                     // truncated sequence
  EXPECT_EQ(escape_markup("\xE2\x82\xAC"), "\xE2\x82\xAC");             // the euro sign is kept
  EXPECT_EQ(format_number(0.12345678), "0.123457");
  EXPECT_EQ(format_number(std::nan("")), "");
}

TEST(ReportJunit, OneTestcasePerRowWithCorrectCounts) {
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  const std::vector<Row> rows = fixture_rows();
  const std::string path = (dir / "junit.xml").string();
  write_junit_xml(rows, fixture_run_info(), path);
  const std::string xml = read_text(path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(markup_problem(xml), "");
  EXPECT_EQ(count(xml, "<testcase "), rows.size());

  const std::map<std::string, int> total = status_counts(rows);
  const auto n = [&](const char* status) { return total.count(status) ? total.at(status) : 0; };
  EXPECT_EQ(count(xml, "<failure "), static_cast<std::size_t>(n("fail")));
  EXPECT_EQ(count(xml, "<error "), static_cast<std::size_t>(n("failed")));
  EXPECT_EQ(count(xml, "<skipped "), static_cast<std::size_t>(n("unavailable")));
  EXPECT_EQ(count(xml, "<system-out>"), static_cast<std::size_t>(n("expected_divergence")));

  // One suite per test, in first-appearance order, with its own counts.
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, int>> per_test;
  for (const Row& r : rows) {
    if (!per_test.count(r.test)) order.push_back(r.test);
    ++per_test[r.test][r.status];
  }
  const std::regex suite(
      "<testsuite name=\"demcheck\\.([a-z_]+)\" tests=\"(\\d+)\" failures=\"(\\d+)\" errors=\"(\\d+)\" "
      "skipped=\"(\\d+)\"");
  std::vector<std::string> seen;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), suite); it != std::sregex_iterator(); ++it) {
    const std::string test = (*it)[1];
    seen.push_back(test);
    std::map<std::string, int>& c = per_test[test];
    int tests = 0;
    for (const auto& [status, k] : c) tests += k;
    EXPECT_EQ(std::stoi((*it)[2]), tests) << test;
    EXPECT_EQ(std::stoi((*it)[3]), c["fail"]) << test;
    EXPECT_EQ(std::stoi((*it)[4]), c["failed"]) << test;
    EXPECT_EQ(std::stoi((*it)[5]), c["unavailable"]) << test;
  }
  EXPECT_EQ(seen, order);
  const std::string head = xml.substr(xml.find("<testsuites "), xml.find('>', xml.find("<testsuites ")));
  EXPECT_NE(head.find("tests=\"" + std::to_string(rows.size()) + "\" failures=\"" + std::to_string(n("fail")) +
                      "\" errors=\"" + std::to_string(n("failed")) + "\" skipped=\"" +
                      std::to_string(n("unavailable")) + "\""),
            std::string::npos)
      << head;

  // Names, and notes with markup characters escaped, δ kept.
  EXPECT_NE(xml.find("classname=\"demcheck.normal_impact.lammps (naive).hooke\" name=\"e=0.100 e_out vs analytic\""),
            std::string::npos);
  EXPECT_NE(xml.find("&quot;asserted&quot; &lt;b&gt;\xCE\xB4&lt;/b&gt;"), std::string::npos);
  EXPECT_EQ(xml.find("<b>"), std::string::npos);

  // A real XML parser agrees, where one is at hand.
  if (!find_in_path(kSystemPython).empty()) {
    const ProcessResult r =
        run_process({kSystemPython, "-c", "import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])", path},
                    dir.string(), (dir / "xml_check.log").string(), 60.0);
    EXPECT_EQ(r.exit_code, 0) << read_text(dir / "xml_check.log");
  }
}

TEST(ReportHtml, EveryRowOnceAndMissingPythonExplained) {
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  const std::vector<Row> rows = fixture_rows();
  ScopedEnvironment no_python("DEMCHECK_PYTHON", "/nonexistent/python3");
  PlotOutcome plots;
  EXPECT_NO_THROW(plots = draw_plots(dir.string()));
  EXPECT_FALSE(plots.drawn);
  EXPECT_NE(plots.reason.find("/nonexistent/python3"), std::string::npos) << plots.reason;
  write_index_html(rows, fixture_run_info(), plots, dir.string());
  const std::string html = read_text(dir / "index.html");

  // One <tr class="s-STATUS"> per row, per status, and nothing else carries the marker.
  for (const auto& [status, n] : status_counts(rows))
    EXPECT_EQ(count(html, "<tr class=\"s-" + status + "\">"), static_cast<std::size_t>(n)) << status;
  EXPECT_EQ(count(html, "<tr class=\"s-"), rows.size());
  EXPECT_EQ(count(html, "<details>"), count(html, "</details>"));

  EXPECT_NE(html.find("Pictures are missing: /nonexistent/python3 could not be run"), std::string::npos);
  EXPECT_TRUE(image_sources(html).empty());
  // Escaped notes; a self-contained page.
  EXPECT_NE(html.find("&lt;b&gt;\xCE\xB4&lt;/b&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<b>\xCE\xB4"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  // Versions and wall times of the run's codes.
  EXPECT_NE(html.find("LAMMPS 29 Sep 2021 - Update 2"), std::string::npos);
  EXPECT_NE(html.find("yade is not installed"), std::string::npos);
  EXPECT_NE(html.find("ae825f2fixture"), std::string::npos);
  EXPECT_NE(html.find("26.1 s"), std::string::npos);
}

TEST(ReportHtml, FailingPlotScriptIsReported) {
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  const fs::path script = dir / "fake_plot.sh";
  std::ofstream(script) << "echo 'ImportError: No module named matplotlib' >&2\nexit 1\n";
  ScopedEnvironment shell("DEMCHECK_PYTHON", "/bin/sh");
  PlotOutcome plots;
  EXPECT_NO_THROW(plots = draw_plots(dir.string(), script.string()));
  EXPECT_FALSE(plots.drawn);
  EXPECT_NE(plots.reason.find("exited with code 1"), std::string::npos) << plots.reason;
  EXPECT_NE(plots.reason.find("No module named matplotlib"), std::string::npos) << plots.reason;
  write_index_html(fixture_rows(), fixture_run_info(), plots, dir.string());
  const std::string html = read_text(dir / "index.html");
  EXPECT_NE(html.find("Pictures are missing"), std::string::npos);
  EXPECT_NE(html.find("No module named matplotlib"), std::string::npos);
  EXPECT_EQ(count(html, "<tr class=\"s-"), fixture_rows().size());
}

TEST(ReportHtml, PlotTimeoutAndMissingScriptAreReported) {
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  const fs::path script = dir / "slow_plot.sh";
  std::ofstream(script) << "sleep 30\n";
  ScopedEnvironment shell("DEMCHECK_PYTHON", "/bin/sh");
  const PlotOutcome slow = draw_plots(dir.string(), script.string(), 0.5);
  EXPECT_FALSE(slow.drawn);
  EXPECT_NE(slow.reason.find("timed out"), std::string::npos) << slow.reason;
  EXPECT_LT(slow.seconds, 10.0);
  const PlotOutcome none = draw_plots(dir.string(), (dir / "no_such_script.py").string());
  EXPECT_FALSE(none.drawn);
  EXPECT_NE(none.reason.find("does not exist"), std::string::npos) << none.reason;
}

}  // namespace
}  // namespace demcheck
