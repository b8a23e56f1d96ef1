// demcheck_measure_yade_scenarios [PART]: every scenario of harness/scenarios/ through the real
// YADE, one group per model; prints each group's wall time and the observables behind
// docs/references/yade.md (test 3: the cases with |e' - e| > 1e-3 and the largest; test 4: every
// 5 deg). PART: only the scenario files whose name contains it (e.g. 3_normal).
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
#include "demcheck/yade/yade.h"
#include "support/cases.h"

using namespace demcheck;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && std::string(argv[1]).rfind("-", 0) == 0)) {
    std::cerr << "usage: " << argv[0] << " [PART]   (only scenario files whose name contains PART)\n";
    return 2;
  }
  const std::string only = argc == 2 ? argv[1] : "";
  const fs::path work = fs::temp_directory_path() / "demcheck-measure-yade";
  std::cout << "work folder " << work.string() << "\n";
  try {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(bundled_scenario_dir()))
      if (entry.path().extension() == ".toml" && entry.path().filename().string().find(only) != std::string::npos)
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      const Scenario s = load_scenario(file.string());
      for (NormalModel model : {NormalModel::hooke, NormalModel::hertz, NormalModel::flores}) {
        const std::vector<Case> group = test::cases_of(s, model);
        if (group.empty()) continue;
        const fs::path dir = work / (file.stem().string() + "-" + to_string(model));
        const auto start = std::chrono::steady_clock::now();
        const std::vector<RunOutput> runs = yade::reference_code().run_group(group, {dir.string(), 600.0});
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "== " << file.filename().string() << " " << to_string(model) << " " << group.size()
                  << " cases, " << wall << " s\n";
        double worst = 0.0;
        for (std::size_t k = 0; k < group.size(); ++k) {
          if (runs[k].status != "ok") {
            if (k == 0) std::cout << "  " << runs[k].status << ": " << runs[k].log << "\n";
            continue;
          }
          const Observables o = extract_observables(group[k], runs[k].trajectory);
          if (s.kind == TestKind{"normal_impact"}) {
            const double error = std::abs(o.values.at("e_out") - group[k].sweep_value);
            if (error > 1e-3) std::cout << "  " << group[k].label << ": e' = " << o.values.at("e_out") << "\n";
            worst = std::max(worst, error);
            continue;
          }
          if (s.kind == TestKind{"oblique_impact"} && std::fmod(group[k].sweep_value, 5.0) != 0.0) continue;
          std::cout << "  " << group[k].label << ":";
          for (const auto& [name, value] : o.values) std::cout << " " << name << "=" << value;
          std::cout << "\n";
        }
        if (s.kind == TestKind{"normal_impact"}) std::cout << "  max |e'-e| = " << worst << "\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
