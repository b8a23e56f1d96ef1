// Finding the data folder at run time (data_dir.h): no source or install path is compiled in.
#include "harness/scenario/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace demcheck {

namespace {

namespace fs = std::filesystem;

constexpr const char* kEnvironmentVariable = "DEMCHECK_DATA_DIR";
constexpr const char* kScenarios = "harness/scenarios";
constexpr const char* kPlotScript = "reports/plot.py";
constexpr const char* kInstalled = "../share/demcheck";  // relative to the executable's folder

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / kScenarios, ec) && fs::is_regular_file(dir / kPlotScript, ec);
}

std::string what_is_looked_for() { return std::string(kScenarios) + "/ and " + kPlotScript; }

// The running program's folder, from /proc/self/exe (symbolic links resolved).
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw DataDirError("cannot find demcheck's data folder (" + what_is_looked_for() +
                             "): /proc/self/exe cannot be read (" + ec.message() + "); set " +
                             kEnvironmentVariable + " to the folder that holds them");
  return exe.parent_path();
}

}  // namespace

fs::path data_dir() {
  const char* configured = std::getenv(kEnvironmentVariable);
  if (configured != nullptr && *configured != '\0') {
    const fs::path dir = fs::absolute(configured);
    if (holds_data(dir)) return dir.lexically_normal();
    throw DataDirError(std::string(kEnvironmentVariable) + "=" + configured + " does not hold " +
                       what_is_looked_for());
  }
  const fs::path exe_dir = executable_dir();
  const fs::path installed = (exe_dir / kInstalled).lexically_normal();
  if (holds_data(installed)) return installed;
  for (fs::path dir = exe_dir;; dir = dir.parent_path()) {
    if (holds_data(dir)) return dir;
    if (dir == dir.parent_path()) break;
  }
  throw DataDirError("cannot find demcheck's data folder (" + what_is_looked_for() + "): not in " +
                     installed.string() + " (an install), nor in " + exe_dir.string() +
                     " or any folder above it (a source tree); " + kEnvironmentVariable +
                     " is not set. Set " + kEnvironmentVariable +
                     " to a demcheck source tree or share/demcheck folder, or install with cmake --install");
}

std::string bundled_scenario_dir() { return (data_dir() / kScenarios).string(); }

std::string chrono_data_dir() { return (data_dir() / "references/chrono/data").string(); }

std::string plot_script() { return (data_dir() / kPlotScript).string(); }

}  // namespace demcheck
