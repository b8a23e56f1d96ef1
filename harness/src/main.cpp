// demcheck: run two-body DEM validation scenarios and write divergence tables.
//   demcheck run FILE.toml --out DIR   one scenario: trajectories, observables, its table
//   demcheck verify [--out DIR]        every bundled scenario: the divergence table
// Exit codes: 0 all rows pass (or are reported), 1 a row failed, 2 bad input (nothing written).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>

#include "demcheck/harness/cross_code.h"
#include "demcheck/harness/recorded.h"
#include "demcheck/harness/results_io.h"
#include "demcheck/harness/scenario.h"
#include "demcheck/harness/verify.h"

namespace {

using namespace demcheck;

constexpr int kExitFail = 1;
constexpr int kExitBadInput = 2;

std::vector<std::string> scenario_files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool any_failure(const std::vector<Row>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.status == "fail" || r.status == "failed"; });
}

void print_summary(const std::vector<Row>& rows, std::ostream& out) {
  std::map<std::string, std::map<std::string, int>> counts;  // test -> status -> n
  std::vector<std::string> order;
  for (const Row& r : rows) {
    if (!counts.count(r.test)) order.push_back(r.test);
    ++counts[r.test][r.status];
  }
  for (const std::string& test : order) {
    out << fmt::format("  {:<16}", test);
    for (const auto& [status, n] : counts[test]) out << fmt::format(" {}={}", status, n);
    out << "\n";
  }
  for (const Row& r : rows)
    if (r.status == "fail" || r.status == "failed")
      out << fmt::format("  FAIL {} {} {} {}: value {:.6g} expected {:.6g} ({})\n", r.test, r.case_label, r.model,
                         r.metric, r.value, r.expected, r.note);
}

std::vector<std::string> warnings_of(const std::vector<CaseResult>& results) {
  std::vector<std::string> warnings;
  for (const CaseResult& r : results)
    for (const std::string& w : r.run.warnings) {
      const std::string line = fmt::format("{} {}: {}", to_string(r.source->model), r.source->label, w);
      warnings.push_back(line);
    }
  return warnings;
}

std::string header(const std::string& title, double seconds, const std::vector<std::string>& warnings) {
  std::string text = fmt::format("# {}\n\nSolver wall time: {:.2f} s.\n", title, seconds);
  if (!warnings.empty()) {
    text += "\n## Warnings\n\n";
    for (const std::string& w : warnings) text += "- " + w + "\n";
  }
  return text;
}

void write_tables(const std::vector<Row>& rows, const std::string& dir, const std::string& header_text) {
  std::filesystem::create_directories(dir);
  write_results_json(rows, (std::filesystem::path(dir) / "results.json").string());
  write_results_md(rows, (std::filesystem::path(dir) / "results.md").string(), header_text);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_command(const std::string& file, const std::string& out_dir, int threads) {
  Scenario scenario;
  try {
    scenario = load_scenario(file);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseResult> results = run_cases(scenario.cases, threads, true);
  const double seconds = seconds_since(start);
  for (const CaseResult& r : results) write_case_outputs(r, out_dir);
  CodeResults solver;
  solver.code = "solver";
  solver.results = results;
  const std::vector<Row> rows = compare_with_analytic(scenario, solver);
  const std::vector<std::string> warnings = warnings_of(results);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  write_tables(rows, out_dir, header("demcheck run " + file, seconds, warnings));
  std::cout << fmt::format("{}: {} cases in {:.2f} s, {} rows -> {}\n", file, results.size(), seconds, rows.size(),
                           out_dir);
  print_summary(rows, std::cout);
  return any_failure(rows) ? kExitFail : 0;
}

struct VerifyOptions {
  std::string scenario_dir;
  std::string out_dir;
  int threads = 1;
  bool require_all = false;
  bool solver_only = false;
  std::vector<std::string> codes;
  double timeout_seconds = 300.0;
};

// Wall time and version per code, summed over the scenarios.
std::string codes_table(const std::vector<std::vector<CodeResults>>& matrix, double total_seconds) {
  std::string md = fmt::format("Wall time of the whole run: {:.2f} s.\n\n| code | version | wall time (s, summed over "
                               "its processes) | status |\n|---|---|---|---|\n", total_seconds);
  for (std::size_t k = 0; k < matrix.front().size(); ++k) {
    double seconds = 0.0;
    for (const auto& scenario : matrix) seconds += scenario[k].wall_seconds;
    const CodeResults& c = matrix.front()[k];
    const std::string name = code_label(c.code, c.variant);
    md += fmt::format("| {} | {} | {:.2f} | {} |\n", name, c.version.empty() ? "-" : c.version, seconds,
                      c.missing.empty() ? c.description : "unavailable: " + c.missing);
  }
  return md + "\n";
}

int verify_command(const VerifyOptions& options) {
  // Every file is validated before anything runs: bad input stops the run with nothing written.
  std::vector<Scenario> scenarios;
  try {
    for (const std::string& file : scenario_files(options.scenario_dir)) scenarios.push_back(load_scenario(file));
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (scenarios.empty()) {
    std::cerr << options.scenario_dir << ": no scenario files (*.toml)\n";
    return kExitBadInput;
  }
  const auto start = std::chrono::steady_clock::now();
  MatrixOptions matrix_options;
  matrix_options.threads = options.threads;
  matrix_options.work_dir = (std::filesystem::path(options.out_dir) / "work").string();
  matrix_options.timeout_seconds = options.timeout_seconds;
  matrix_options.solver_only = options.solver_only;
  matrix_options.codes = options.codes;
  const std::vector<std::vector<CodeResults>> matrix = run_matrix(scenarios, matrix_options);

  std::vector<Row> rows;
  std::vector<PairwiseEntry> pairwise;
  std::vector<std::string> warnings;
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    const Scenario& s = scenarios[si];
    const std::vector<CodeResults>& codes = matrix[si];
    auto append = [&rows](std::vector<Row> more) { rows.insert(rows.end(), more.begin(), more.end()); };
    for (const CodeResults& code : codes) append(compare_with_analytic(s, code));
    for (std::size_t k = 1; k < codes.size(); ++k) append(compare_codes(s, codes[k], codes[0]));
    append(trajectory_divergence(s, codes));
    const std::vector<PairwiseEntry> entries = pairwise_summary(s, codes);
    pairwise.insert(pairwise.end(), entries.begin(), entries.end());
    for (const std::string& w : warnings_of(codes[0].results)) warnings.push_back(s.test + " " + w);
  }
  if (!options.solver_only) {
    try {
      const std::vector<Row> recorded = chrono_recorded_rows(scenarios, matrix, DEMCHECK_CHRONO_DATA);
      rows.insert(rows.end(), recorded.begin(), recorded.end());
    } catch (const std::exception& e) {
      std::cerr << "chrono-recorded: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  const double seconds = seconds_since(start);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  const std::string timing = codes_table(matrix, seconds);
  write_tables(rows, options.out_dir, header("demcheck verify", seconds, warnings) + "\n" + timing +
                                           pairwise_markdown(pairwise));
  std::cout << timing;
  std::cout << fmt::format("{} rows in {:.2f} s -> {}/results.json\n", rows.size(), seconds, options.out_dir);
  print_summary(rows, std::cout);
  bool missing = false;
  for (const CodeResults& c : matrix.front())
    if (!c.missing.empty()) {
      std::cout << fmt::format("  {} unavailable: {}\n", c.code, c.missing);
      missing = true;
    }
  if (any_failure(rows)) return kExitFail;
  if (options.require_all && missing) {
    std::cout << "  --require-all: a reference code is not installed\n";
    return kExitFail;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"demcheck: verify DEM contact models against closed forms (Sunday et al. 2020 two-body tests)"};
  app.require_subcommand(1);
  int threads = default_threads();
  app.add_option("--threads", threads, "worker threads (default: the core count)")->check(CLI::PositiveNumber);

  std::string file, run_out;
  CLI::App* run = app.add_subcommand("run", "run one scenario file: per case trajectory.csv, contacts.csv, "
                                            "observables.json, and the scenario's results.json/results.md");
  run->add_option("FILE", file, "scenario file (.toml)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", run_out, "output folder")->required();

  VerifyOptions verify_options;
  verify_options.out_dir = "reports/verify";
  verify_options.scenario_dir = DEMCHECK_SCENARIO_DIR;
  CLI::App* verify = app.add_subcommand("verify", "run every bundled scenario through the solver and every "
                                                  "reference code and write the divergence table (results.json, "
                                                  "results.md); exit 1 if any row fails");
  verify->add_option("--out", verify_options.out_dir, "output folder (default reports/verify)");
  verify->add_option("--scenarios", verify_options.scenario_dir, "folder of scenario files (default: the bundled ones)")
      ->check(CLI::ExistingDirectory);
  verify->add_flag("--require-all", verify_options.require_all,
                   "fail if a reference code (lmp, yade) is not installed, instead of reporting it unavailable");
  verify->add_flag("--solver-only", verify_options.solver_only, "run the solver and the closed forms only");
  verify->add_option("--codes", verify_options.codes, "run only these reference codes (lammps, yade, bullet)")
      ->delimiter(',');
  verify->add_option("--timeout", verify_options.timeout_seconds, "seconds per reference process (default 300)")
      ->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run) return run_command(file, run_out, threads);
    verify_options.threads = threads;
    return verify_command(verify_options);
  } catch (const std::exception& e) {
    std::cerr << "demcheck: " << e.what() << "\n";
    return kExitFail;
  }
}
