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
  const std::vector<Row> rows = compare_with_analytic(scenario, results);
  const std::vector<std::string> warnings = warnings_of(results);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  write_tables(rows, out_dir, header("demcheck run " + file, seconds, warnings));
  std::cout << fmt::format("{}: {} cases in {:.2f} s, {} rows -> {}\n", file, results.size(), seconds, rows.size(),
                           out_dir);
  print_summary(rows, std::cout);
  return any_failure(rows) ? kExitFail : 0;
}

int verify_command(const std::string& scenario_dir, const std::string& out_dir, int threads) {
  // Every file is validated before anything runs: bad input stops the run with nothing written.
  std::vector<Scenario> scenarios;
  try {
    for (const std::string& file : scenario_files(scenario_dir)) scenarios.push_back(load_scenario(file));
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (scenarios.empty()) {
    std::cerr << scenario_dir << ": no scenario files (*.toml)\n";
    return kExitBadInput;
  }
  std::vector<Row> rows;
  std::vector<std::string> warnings;
  const auto start = std::chrono::steady_clock::now();
  for (const Scenario& scenario : scenarios) {
    const auto scenario_start = std::chrono::steady_clock::now();
    const std::vector<CaseResult> results = run_cases(scenario.cases, threads, false);
    const std::vector<Row> scenario_rows = compare_with_analytic(scenario, results);
    rows.insert(rows.end(), scenario_rows.begin(), scenario_rows.end());
    for (const std::string& w : warnings_of(results)) warnings.push_back(scenario.test + " " + w);
    std::cout << fmt::format("{:<16} {:>4} cases {:>7.2f} s\n", scenario.test, scenario.cases.size(),
                             seconds_since(scenario_start));
  }
  const double seconds = seconds_since(start);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  write_tables(rows, out_dir, header("demcheck verify", seconds, warnings));
  std::cout << fmt::format("{} rows in {:.2f} s -> {}/results.json\n", rows.size(), seconds, out_dir);
  print_summary(rows, std::cout);
  return any_failure(rows) ? kExitFail : 0;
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

  std::string verify_out = "reports/verify", scenario_dir = DEMCHECK_SCENARIO_DIR;
  CLI::App* verify = app.add_subcommand("verify", "run every bundled scenario and write the divergence table "
                                                  "(results.json, results.md); exit 1 if any row fails");
  verify->add_option("--out", verify_out, "output folder (default reports/verify)");
  verify->add_option("--scenarios", scenario_dir, "folder of scenario files (default: the bundled ones)")
      ->check(CLI::ExistingDirectory);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run) return run_command(file, run_out, threads);
    return verify_command(scenario_dir, verify_out, threads);
  } catch (const std::exception& e) {
    std::cerr << "demcheck: " << e.what() << "\n";
    return kExitFail;
  }
}
