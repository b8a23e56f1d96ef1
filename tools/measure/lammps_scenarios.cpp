// demcheck_measure_lammps_scenarios [FILE]: whole scenarios through the real `lmp`, Hooke and
// Hertz, the workaround and the naive mapping; prints the wall time of each group and the
// observables behind docs/references/lammps.md (test 3: the largest |e' - e|). FILE: one scenario
// file name of harness/scenarios/ (e.g. 3_normal_impact.toml); default: tests 1, 3, 4, 6 and 7.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "harness/scenario/data_dir.h"
#include "harness/observe/observables.h"
#include "harness/scenario/scenario.h"
#include "demcheck/lammps/lammps.h"
#include "support/cases.h"

using namespace demcheck;
using namespace demcheck::lammps;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && std::string(argv[1]).rfind("-", 0) == 0)) {
    std::cerr << "usage: " << argv[0] << " [SCENARIO_FILE]   (a file name of harness/scenarios/)\n";
    return 2;
  }
  std::vector<std::string> files = {"1_stack.toml", "3_normal_impact.toml", "4_oblique_impact.toml", "6_rolling.toml",
                                    "7_spinning.toml"};
  if (argc == 2) files = {argv[1]};
  const fs::path work = fs::temp_directory_path() / "demcheck-measure-lammps";
  std::cout << "work folder " << work.string() << "\n";
  try {
    const fs::path scenarios = bundled_scenario_dir();
    for (const std::string& file : files) {
      const Scenario s = load_scenario((scenarios / file).string());
      for (NormalModel model : {NormalModel::hooke, NormalModel::hertz}) {
        for (Mapping mapping : {Mapping::workaround, Mapping::naive}) {
          const std::vector<Case> g = test::cases_of(s, model);
          const fs::path dir = work / (file + to_string(model) + to_string(mapping));
          fs::remove_all(dir);
          fs::create_directories(dir);
          const auto start = std::chrono::steady_clock::now();
          const auto out = reference_code(mapping).run_group(g, {dir.string(), 300.0});
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::cout << "== " << file << " " << to_string(model) << " " << to_string(mapping) << " wall " << wall
                    << " s\n";
          double max_err = 0.0;
          for (std::size_t k = 0; k < g.size(); ++k) {
            if (out[k].status != "ok") {
              std::cout << g[k].label << " " << out[k].status << " " << out[k].log << "\n";
              continue;
            }
            const Observables o = extract_observables(g[k], out[k].trajectory);
            if (g[k].kind == TestKind{"normal_impact"}) {
              max_err = std::max(max_err, std::abs(o.values.at("e_out") - g[k].sweep_value));
              continue;
            }
            if (g[k].kind == TestKind{"oblique_impact"} && g[k].sweep_value < 60.0 &&
                std::fmod(g[k].sweep_value, 10.0) != 0.0)
              continue;
            std::cout << g[k].label;
            for (const auto& [name, v] : o.values) std::cout << " " << name << "=" << v;
            std::cout << "\n";
          }
          if (s.kind == TestKind{"normal_impact"}) std::cout << "max |e'-e| = " << max_err << "\n";
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
