// The report's pictures: reports/plot.py run by the system Python on the hand-made fixture
// tests/data/report/ (skipped without python3, or without matplotlib and numpy where they are
// needed), and the page that shows them. junit.xml and index.html alone: report_test.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "demcheck/core/subprocess.h"
#include "harness/report/report.h"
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

constexpr std::size_t kMaxPngBytes = 300 * 1024;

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
