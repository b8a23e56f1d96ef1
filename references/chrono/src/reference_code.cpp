// Chrono in the registry of codes: a recorded code, whose rows come from data/ (provenance and the
// driver that wrote them in data/README.md and driver/README.md).
#include <filesystem>

#include "demcheck/chrono/chrono.h"

namespace demcheck::chrono {

ReferenceCode reference_code(const std::string& data_dir) {
  ReferenceCode code;
  code.name = kCodeName;
  code.description = "Project Chrono's SMC code (commit 7689fbc02d, multicore and sequential), recorded: not run here";
  code.recorded = [data_dir](const std::vector<Scenario>& scenarios) { return load_recorded(data_dir, scenarios); };
  code.version = [] { return std::string("Chrono 7689fbc02d (recorded)"); };
  code.missing = [data_dir] {
    std::error_code error;
    return std::filesystem::is_directory(data_dir, error) ? std::string()
                                                          : data_dir + ": no folder of recorded Chrono runs";
  };
  return code;
}

}  // namespace demcheck::chrono
