// The folder of the files demcheck reads at run time, found when the program runs (no path is
// compiled in). It holds them in the source tree's layout:
//   harness/scenarios/       the bundled scenario files (verify's and nightly's default --scenarios)
//   references/chrono/data/  Chrono's recorded output (the chrono-recorded rows)
//   reports/plot.py          the report's pictures
// Looked for in this order:
//   1. $DEMCHECK_DATA_DIR when it is set and not empty: it must hold the files, nothing else is tried;
//   2. <the executable's folder>/../share/demcheck: what `cmake --install` writes beside bin/demcheck;
//   3. the executable's folder and every folder above it, nearest first: the source tree a build
//      folder inside it was configured from (build/demcheck finds the tree above build/).
// A folder holds the files when it has harness/scenarios/ and reports/plot.py.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace demcheck {

// No folder holds the files; what() names the files and every place looked at.
class DataDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The data folder (absolute). Throws DataDirError.
std::filesystem::path data_dir();

// Paths inside data_dir(). Each throws DataDirError.
std::string bundled_scenario_dir();  // harness/scenarios
std::string chrono_data_dir();       // references/chrono/data
std::string plot_script();           // reports/plot.py

}  // namespace demcheck
