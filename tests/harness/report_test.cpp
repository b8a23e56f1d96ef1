// The report: junit.xml, index.html and the pictures of reports/plot.py, from the hand-made fixture
// tests/data/report/ (the layout of docs/report-data.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "demcheck/harness/report.h"
#include "demcheck/harness/report_data.h"
#include "demcheck/harness/results_io.h"
#include "demcheck/core/subprocess.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;

const fs::path kFixture = fs::path(DEMCHECK_TEST_DATA) / "report";
constexpr const char* kSystemPython = "/usr/bin/python3";
constexpr std::size_t kMaxPngBytes = 300 * 1024;
const std::vector<std::string> kFixtureTests = {"stack",   "cohesion", "normal_impact", "oblique_impact",
                                                "sliding", "rolling",  "spinning"};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& needle) {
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
    path = fs::temp_directory_path() / ("demcheck_report_" + std::to_string(::getpid()) + "_" +
                                        test->test_suite_name() + "_" + test->name());
    fs::remove_all(path);
    fs::copy(kFixture, path, fs::copy_options::recursive);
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
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

std::vector<Row> fixture_rows() { return read_results_json((kFixture / "results.json").string()); }

RunInfo fixture_run_info() { return run_info_from_json(nlohmann::json::parse(read_text(kFixture / "run.json"))); }

// Sets an environment variable for one test, restoring the previous value afterwards.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) previous_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (previous_) setenv(name_, previous_->c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> previous_;
};

// "" when the system Python can import matplotlib and numpy, else why not.
std::string matplotlib_missing() {
  const fs::path log = fs::temp_directory_path() / ("demcheck_report_probe_" + std::to_string(::getpid()) + ".log");
  const ProcessResult r = run_process({kSystemPython, "-c", "import matplotlib, numpy"}, ".", log.string(), 60.0);
  std::string reason;
  if (!r.started) reason = std::string(kSystemPython) + " is not installed";
  else if (r.exit_code != 0) reason = std::string(kSystemPython) + " cannot import matplotlib/numpy: " + read_text(log);
  fs::remove(log);
  return reason.empty() ? "" : reason + " (apt-get install python3-matplotlib python3-numpy)";
}

#define SKIP_WITHOUT_MATPLOTLIB()                     \
  do {                                                \
    const std::string missing = matplotlib_missing(); \
    if (!missing.empty()) GTEST_SKIP() << missing;    \
  } while (false)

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

// Every <img src="..."> of the page.
std::vector<std::string> image_sources(const std::string& html) {
  std::vector<std::string> sources;
  const std::regex img("<img src=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    sources.push_back((*it)[1]);
  return sources;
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

// plot.py itself, run by a Python that cannot import matplotlib (-S: no site packages).
TEST(ReportPlots, PlotScriptWithoutMatplotlibSaysWhy) {
  if (find_in_path(kSystemPython).empty()) GTEST_SKIP() << kSystemPython << " is not installed";
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  const fs::path python = dir / "python-without-site";
  std::ofstream(python) << "#!/bin/sh\nexec " << kSystemPython << " -S \"$@\"\n";
  fs::permissions(python, fs::perms::owner_all);
  ScopedEnvironment bare_python("DEMCHECK_PYTHON", python.string());
  const PlotOutcome plots = draw_plots(dir.string());
  EXPECT_FALSE(plots.drawn);
  EXPECT_NE(plots.reason.find("matplotlib/numpy cannot be imported"), std::string::npos) << plots.reason;
  const nlohmann::json manifest = nlohmann::json::parse(read_text(dir / "plots" / "manifest.json"));
  EXPECT_NE(manifest.at("error").get<std::string>().find("matplotlib"), std::string::npos);
  write_index_html(fixture_rows(), fixture_run_info(), plots, dir.string());
  const std::string html = read_text(dir / "index.html");
  EXPECT_NE(html.find("Pictures are missing"), std::string::npos);
  EXPECT_NE(html.find("matplotlib/numpy cannot be imported"), std::string::npos);
  EXPECT_TRUE(image_sources(html).empty());
}

TEST(ReportPlots, FixtureDrawsEveryTestAndThePageShowsThem) {
  SKIP_WITHOUT_MATPLOTLIB();
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  ScopedEnvironment system_python("DEMCHECK_PYTHON", kSystemPython);
  const std::vector<Row> rows = fixture_rows();
  const PlotOutcome plots = write_report(rows, fixture_run_info(), dir.string());
  ASSERT_TRUE(plots.drawn) << plots.reason << "\n" << read_text(dir / "work" / "plot.log");

  const nlohmann::json manifest = nlohmann::json::parse(read_text(dir / "plots" / "manifest.json"));
  EXPECT_EQ(manifest.at("error"), "");
  EXPECT_TRUE(manifest.at("missing").empty()) << manifest.at("missing").dump(1);
  std::map<std::string, int> per_test;
  std::set<std::string> files;
  for (const nlohmann::json& p : manifest.at("plots")) {
    ++per_test[p.at("test").get<std::string>()];
    const std::string file = p.at("file");
    files.insert(file);
    EXPECT_EQ(file.rfind("plots/", 0), 0u) << file;
    ASSERT_TRUE(fs::is_regular_file(dir / file)) << file;
    EXPECT_LT(fs::file_size(dir / file), kMaxPngBytes) << file;
    EXPECT_EQ(read_text(dir / file).substr(1, 3), "PNG") << file;
    EXPECT_FALSE(p.at("caption").get<std::string>().empty()) << file;
  }
  for (const std::string& t : kFixtureTests) EXPECT_GT(per_test[t], 0) << t;

  const std::string html = read_text(dir / "index.html");
  const std::vector<std::string> sources = image_sources(html);
  for (const std::string& src : sources) EXPECT_TRUE(fs::is_regular_file(dir / src)) << src;
  EXPECT_EQ(std::set<std::string>(sources.begin(), sources.end()), files);
  EXPECT_EQ(sources.size(), files.size());
  EXPECT_EQ(html.find("Pictures are missing"), std::string::npos);
  EXPECT_EQ(count(html, "<tr class=\"s-"), rows.size());
  EXPECT_EQ(count(read_text(dir / "junit.xml"), "<testcase "), rows.size());
}

TEST(ReportPlots, SameInputSameBytes) {
  SKIP_WITHOUT_MATPLOTLIB();
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  ScopedEnvironment system_python("DEMCHECK_PYTHON", kSystemPython);
  ASSERT_TRUE(draw_plots(dir.string()).drawn);
  std::map<std::string, std::string> first;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "plots")) first[e.path().string()] = read_text(e.path());
  ASSERT_TRUE(draw_plots(dir.string()).drawn);
  std::map<std::string, std::string> second;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "plots")) second[e.path().string()] = read_text(e.path());
  EXPECT_EQ(first.size(), second.size());
  EXPECT_TRUE(first == second) << "plot.py output differs between two runs on the same input";
  for (const auto& [path, bytes] : first) EXPECT_EQ(bytes.find("Matplotlib version"), std::string::npos) << path;
}

TEST(ReportPlots, RowsOnlyWithoutTrajectoryData) {
  SKIP_WITHOUT_MATPLOTLIB();
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "data"))  // all but data/plots.json
    if (e.path().filename() != "plots.json") fs::remove_all(e.path());
  ScopedEnvironment system_python("DEMCHECK_PYTHON", kSystemPython);
  const PlotOutcome plots = draw_plots(dir.string());
  ASSERT_TRUE(plots.drawn) << plots.reason;
  const nlohmann::json manifest = nlohmann::json::parse(read_text(dir / "plots" / "manifest.json"));
  std::set<std::string> drawn, missing;
  for (const nlohmann::json& p : manifest.at("plots")) drawn.insert(p.at("test"));
  for (const nlohmann::json& m : manifest.at("missing")) {
    missing.insert(m.at("test"));
    EXPECT_NE(m.at("reason").get<std::string>().find("data/index.json"), std::string::npos) << m.dump();
  }
  EXPECT_EQ(drawn, (std::set<std::string>{"normal_impact", "oblique_impact"}));
  EXPECT_EQ(missing, (std::set<std::string>{"stack", "cohesion", "sliding", "rolling", "spinning"}));
  write_index_html(fixture_rows(), fixture_run_info(), plots, dir.string());
  const std::string html = read_text(dir / "index.html");
  EXPECT_EQ(count(html, "Picture missing: no data/index.json"), 5u);
  for (const std::string& src : image_sources(html)) EXPECT_TRUE(fs::is_regular_file(dir / src)) << src;
}

TEST(ReportPlots, BrokenTrajectoryIsMissingAndTheOthersAreDrawn) {
  SKIP_WITHOUT_MATPLOTLIB();
  const FixtureCopy copy;
  const fs::path& dir = copy.path;
  for (const char* code : {"solver", "lammps"})
    std::ofstream(dir / "data" / "stack" / code / "hooke_5_spheres.csv") << "t,body,x\nnot,a,number\n";
  fs::remove(dir / "data" / "rolling" / "lammps" / "hooke_v0_1.csv");  // one code of three
  ScopedEnvironment system_python("DEMCHECK_PYTHON", kSystemPython);
  const PlotOutcome plots = draw_plots(dir.string());
  ASSERT_TRUE(plots.drawn) << plots.reason;
  const nlohmann::json manifest = nlohmann::json::parse(read_text(dir / "plots" / "manifest.json"));
  std::set<std::string> drawn;
  std::string rolling_caption;
  for (const nlohmann::json& p : manifest.at("plots")) {
    drawn.insert(p.at("test"));
    if (p.at("test") == "rolling") rolling_caption = p.at("caption");
  }
  ASSERT_EQ(manifest.at("missing").size(), 1u) << manifest.dump(1);
  EXPECT_EQ(manifest.at("missing")[0].at("test"), "stack");
  EXPECT_NE(manifest.at("missing")[0].at("reason").get<std::string>().find("failed"), std::string::npos);
  EXPECT_EQ(drawn.size(), kFixtureTests.size() - 1);
  EXPECT_NE(rolling_caption.find("does not exist"), std::string::npos) << rolling_caption;
}

}  // namespace
}  // namespace demcheck
