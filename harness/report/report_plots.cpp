// Drawing the report's pictures: reports/plot.py run as a subprocess with a timeout. A missing
// Python or matplotlib is not an error of the run: the page says the pictures are missing and why.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/scenario/data_dir.h"
#include "harness/report/report.h"
#include "demcheck/core/subprocess.h"

namespace demcheck {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultPython = "/usr/bin/python3";
constexpr int kLogLinesInReason = 6;         // enough for plot.py's one-line message or a short traceback
constexpr std::size_t kMaxReasonChars = 800;

std::string python_program() {
  const char* configured = std::getenv("DEMCHECK_PYTHON");
  return configured != nullptr && *configured != '\0' ? configured : kDefaultPython;
}

// The first lines of the log (and its last line, where a Python traceback names the error).
std::string log_excerpt(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, head, last;
  int kept = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (kept < kLogLinesInReason) {
      head += (kept == 0 ? "" : " | ") + line;
      ++kept;
    } else {
      last = line;
    }
  }
  if (!last.empty()) head += " | ... | " + last;
  if (head.size() > kMaxReasonChars) head = head.substr(0, kMaxReasonChars) + " ...";
  return head;
}

void remove_stale_pictures(const fs::path& plots) {
  std::error_code ec;
  if (!fs::is_directory(plots, ec)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(plots, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.json" || entry.path().extension() == ".png") fs::remove(entry.path(), ec);
  }
}

PlotOutcome run_plot_script(const std::string& dir, const std::string& script, double timeout_seconds) {
  PlotOutcome outcome;
  const fs::path root = fs::absolute(dir);
  if (!fs::is_regular_file(script)) {
    outcome.reason = "the plot script " + script + " does not exist";
    return outcome;
  }
  fs::create_directories(root / "work");
  remove_stale_pictures(root / "plots");
  const std::string python = python_program();
  const std::string log_path = (root / "work" / "plot.log").string();
  const ProcessResult run = run_process({python, fs::absolute(script).string(), root.string()}, root.string(),
                                        log_path, timeout_seconds);
  outcome.seconds = run.wall_seconds;
  if (!run.started) {
    outcome.reason = python + " could not be run (set DEMCHECK_PYTHON to a Python 3 with matplotlib, or "
                     "apt-get install python3 python3-matplotlib python3-numpy)";
    return outcome;
  }
  if (run.timed_out || run.exit_code != 0) {
    outcome.reason = describe_failure(run, python + " " + script);
    const std::string excerpt = log_excerpt(log_path);
    if (!excerpt.empty()) outcome.reason += ": " + excerpt;
    return outcome;
  }
  const fs::path manifest = root / "plots" / "manifest.json";
  std::ifstream in(manifest);
  if (!in) {
    outcome.reason = "plot.py exited 0 but wrote no " + manifest.string() + "; log: " + log_path;
    return outcome;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    outcome.reason = manifest.string() + " is not valid JSON; log: " + log_path;
    return outcome;
  }
  const std::string error = j.value("error", "");
  if (!error.empty()) {
    outcome.reason = error;
    return outcome;
  }
  outcome.drawn = true;
  return outcome;
}

}  // namespace

PlotOutcome draw_plots(const std::string& dir, const std::string& script, double timeout_seconds) {
  try {
    return run_plot_script(dir, script.empty() ? plot_script() : script, timeout_seconds);
  } catch (const std::exception& e) {  // no data folder, a filesystem error: still no reason to fail the run
    PlotOutcome outcome;
    outcome.reason = std::string("the pictures could not be drawn: ") + e.what();
    return outcome;
  }
}

}  // namespace demcheck
