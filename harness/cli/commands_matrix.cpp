// `demcheck run`, `verify` and `nightly`: run scenarios through the codes, write the table and the
// report folder; nightly also stores the run in the history database.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "harness/cli/commands.h"
#include "harness/compare/compare.h"
#include "harness/compare/invariance.h"
#include "harness/run/invariance.h"
#include "harness/run/matrix.h"
#include "harness/history/history.h"
#include "harness/history/mutation_rows.h"
#include "harness/history/nightly.h"
#include "harness/run/progress.h"
#include "harness/compare/recorded.h"
#include "harness/report/report.h"
#include "harness/report/report_data.h"
#include "harness/report/parameters.h"
#include "harness/report/results_io.h"
#include "harness/scenario/scenario.h"
#include "harness/compare/solver_paths.h"
#include "harness/report/case_outputs.h"
#include "harness/run/run_cases.h"

namespace demcheck {

namespace {

// Scenarios that only `demcheck nightly` runs: this folder inside the --scenarios folder.
constexpr const char* kNightlyScenarioFolder = "nightly";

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
      out << fmt::format("  FAIL {} {} {} {} {}: value {:.6g} expected {:.6g} ({})\n", r.test, r.case_label, r.model,
                         code_label(r.code, r.variant), r.metric, r.value, r.expected, r.note);
}

std::vector<std::string> warnings_of(const std::vector<CaseResult>& results) {
  std::vector<std::string> warnings;
  for (const CaseResult& r : results)
    for (const std::string& w : r.run.warnings)
      warnings.push_back(fmt::format("{} {}: {}", to_string(r.source->model), r.source->label, w));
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

// Wall time and version per code, summed over the scenarios.
std::string codes_table(const RunInfo& info) {
  std::string md = fmt::format("Wall time of the whole run: {:.2f} s.\n\n| code | version | wall time (s, summed over "
                               "its processes) | status |\n|---|---|---|---|\n", info.wall_seconds);
  for (const CodeInfo& c : info.codes)
    md += fmt::format("| {} | {} | {:.2f} | {} |\n", code_label(c.code, c.variant), c.version.empty() ? "-" : c.version,
                      c.wall_seconds, c.missing.empty() ? c.description : "unavailable: " + c.missing);
  return md + "\n";
}

// Everything one matrix run produces before it is written.
struct MatrixRun {
  std::vector<Scenario> scenarios;
  std::vector<std::vector<CodeResults>> matrix;
  std::vector<Row> rows;
  std::vector<PairwiseEntry> pairwise;
  std::vector<std::string> warnings;
  RunInfo info;
  std::vector<RecordedGiven> recorded;  // the recorded codes' runs, for what they were given
};

// Loads every scenario (all are validated before anything runs) and runs the matrix. Returns
// kExitBadInput with the message printed when a file is bad, else 0.
int run_matrix_command(const MatrixCommandOptions& options, const std::string& kind, MatrixRun& out) {
  const std::string started_at = utc_timestamp();
  ScenarioOptions scenario_options;
  scenario_options.nightly = kind == "nightly";
  try {
    std::vector<std::string> files = scenario_files(options.scenario_dir);
    // The nightly run adds the folder's nightly/ scenarios (the reduced-gravity matrix, too long for
    // verify), after the folder's own, so that each recorded run meets its Earth case first.
    const std::filesystem::path nightly_dir = std::filesystem::path(options.scenario_dir) / kNightlyScenarioFolder;
    if (kind == "nightly" && std::filesystem::is_directory(nightly_dir))
      for (const std::string& file : scenario_files(nightly_dir.string())) files.push_back(file);
    for (const std::string& file : files)
      out.scenarios.push_back(load_scenario(file, scenario_options));
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (out.scenarios.empty()) {
    std::cerr << options.scenario_dir << ": no scenario files (*.toml)\n";
    return kExitBadInput;
  }
  const auto start = std::chrono::steady_clock::now();
  Progress progress(stderr, is_terminal(stderr));
  MatrixOptions matrix_options;
  matrix_options.threads = options.threads;
  matrix_options.work_dir = (std::filesystem::path(options.out_dir) / "work").string();
  matrix_options.timeout_seconds = options.timeout_seconds;
  matrix_options.solver_only = options.solver_only;
  matrix_options.many_body_solver = options.many_body_solver;
  matrix_options.codes = options.codes;
  matrix_options.progress = &progress;
  out.matrix = run_matrix(out.scenarios, matrix_options);
  progress.finish();

  for (std::size_t si = 0; si < out.scenarios.size(); ++si) {
    const Scenario& s = out.scenarios[si];
    const std::vector<CodeResults>& codes = out.matrix[si];
    auto append = [&out](std::vector<Row> more) { out.rows.insert(out.rows.end(), more.begin(), more.end()); };
    for (const CodeResults& code : codes) append(compare_with_analytic(s, code));
    for (std::size_t k = 1; k < codes.size(); ++k) append(compare_codes(s, codes[k], codes[0]));
    append(trajectory_divergence(s, codes));
    const std::vector<PairwiseEntry> entries = pairwise_summary(s, codes);
    out.pairwise.insert(out.pairwise.end(), entries.begin(), entries.end());
    for (const std::string& w : warnings_of(codes[0].results)) out.warnings.push_back(s.test + " " + w);
  }
  {
    const std::vector<Row> paths = solver_path_rows(out.scenarios, out.matrix, options.many_body_solver, options.threads);
    out.rows.insert(out.rows.end(), paths.begin(), paths.end());
  }
  if (!options.solver_only) {
    for (const ReferenceCode& code : recorded_codes()) {
      if (!options.codes.empty() &&
          std::find(options.codes.begin(), options.codes.end(), code.name) == options.codes.end())
        continue;
      try {
        const std::vector<Row> recorded = recorded_rows(code, out.scenarios, out.matrix);
        out.rows.insert(out.rows.end(), recorded.begin(), recorded.end());
        out.recorded.push_back({code.name, code.recorded(out.scenarios)});
      } catch (const std::exception& e) {
        std::cerr << code.name << ": " << e.what() << "\n";
        return kExitBadInput;
      }
    }
  }
  if (options.invariance || kind == "nightly") {
    matrix_options.progress = nullptr;
    for (const invariance::InvarianceRun& transformed : invariance::run_invariance(out.scenarios, matrix_options)) {
      const std::vector<Row> rows = invariance::invariance_rows(out.scenarios, out.matrix, transformed);
      out.rows.insert(out.rows.end(), rows.begin(), rows.end());
    }
  }
  if (kind == "nightly") {
    const std::vector<Row> dt_rows = dt_sweep_rows(out.scenarios, options.threads);
    out.rows.insert(out.rows.end(), dt_rows.begin(), dt_rows.end());
  }
  out.info = collect_run_info(kind, started_at, seconds_since(start), out.matrix, !options.solver_only);
  return 0;
}

// The report folder: tables, run.json, the kept trajectories, junit.xml, pictures, index.html.
void write_report_folder(const MatrixRun& run, const std::string& dir, const std::string& title) {
  for (const std::string& w : run.warnings) std::cerr << "warning: " << w << "\n";
  const std::string timing = codes_table(run.info);
  double solver_seconds = 0.0;
  for (const CodeInfo& c : run.info.codes)
    if (c.code == "solver") solver_seconds = c.wall_seconds;
  const std::vector<ParameterEntry> given = collect_parameters(run.scenarios, run.matrix, run.recorded);
  std::filesystem::create_directories(dir);
  write_parameters_json(given, dir);
  write_tables(run.rows, dir, header(title, solver_seconds, run.warnings) + "\n" + timing +
                                  pairwise_markdown(run.pairwise) + parameters_markdown(given));
  write_run_json(run.info, run.rows, dir);
  write_report_data(run.scenarios, run.matrix, dir);
  std::cout << timing;
  const auto start = std::chrono::steady_clock::now();
  const PlotOutcome plots = write_report(run.rows, run.info, dir);
  std::cout << fmt::format("report (junit.xml, pictures, index.html): {:.2f} s{}\n", seconds_since(start),
                           plots.drawn ? fmt::format(", plot.py {:.2f} s", plots.seconds)
                                       : "; pictures missing: " + plots.reason);
}

int finish_matrix_command(const MatrixCommandOptions& options, const MatrixRun& run) {
  std::cout << fmt::format("{} rows in {:.2f} s -> {}/index.html\n", run.rows.size(), run.info.wall_seconds,
                           options.out_dir);
  print_summary(run.rows, std::cout);
  bool missing = false;
  for (const CodeInfo& c : run.info.codes)
    if (!c.missing.empty()) {
      std::cout << fmt::format("  {} unavailable: {}\n", c.code, c.missing);
      missing = true;
    }
  if (any_failure(run.rows)) return kExitFail;
  if (options.require_all && missing) {
    std::cout << "  --require-all: a reference code is not installed\n";
    return kExitFail;
  }
  return 0;
}

// The files a stored run keeps for its report: the kept trajectories (data/), as written.
std::vector<StoredFile> report_files(const std::string& dir) {
  std::vector<StoredFile> files;
  const std::filesystem::path root(dir);
  if (!std::filesystem::exists(root / "data")) return files;
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / "data"))
    if (entry.is_regular_file()) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  for (const std::filesystem::path& p : paths) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    files.push_back({std::filesystem::relative(p, root).generic_string(), content.str()});
  }
  return files;
}

}  // namespace

int run_command(const RunCommandOptions& options) {
  const std::string& file = options.file;
  const std::string& out_dir = options.out_dir;
  Scenario scenario;
  try {
    scenario = load_scenario(file);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const ReferenceCode* reference = nullptr;
  const std::vector<ReferenceCode> codes = reference_codes();
  if (options.code != "solver") {
    for (const ReferenceCode& c : codes)
      if (c.name == options.code && c.variant.empty()) reference = &c;
    if (reference == nullptr) {
      std::cerr << "demcheck run: --code " << options.code << ": expected solver or one of " << code_names(true) << "\n";
      return kExitBadInput;
    }
  }
  if (options.mpi_ranks > 1 && options.code != "lammps") {
    std::cerr << "demcheck run: --mpi " << options.mpi_ranks << " needs --code lammps (the only code run under MPI)\n";
    return kExitBadInput;
  }
  const auto start = std::chrono::steady_clock::now();
  CodeResults solver;
  if (reference == nullptr) {
    solver.code = "solver";
    solver.results = run_cases(scenario.cases, options.threads, true);
  } else {
    ReferenceContext context;
    context.work_dir = (std::filesystem::path(out_dir) / "work").string();
    context.timeout_seconds = options.timeout_seconds;
    context.mpi_ranks = options.mpi_ranks;
    solver = run_reference(scenario, *reference, context);
  }
  const std::vector<CaseResult>& results = solver.results;
  const double seconds = seconds_since(start);
  for (const CaseResult& r : results)
    if (r.run.status == "ok") write_case_outputs(r, out_dir);
  const std::vector<Row> rows = compare_with_analytic(scenario, solver);
  const std::vector<std::string> warnings = warnings_of(results);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  const std::vector<ParameterEntry> given = collect_parameters({scenario}, {{solver}});
  write_tables(rows, out_dir, header("demcheck run " + file, seconds, warnings) + parameters_markdown(given));
  write_parameters_json(given, out_dir);
  std::cout << fmt::format("{}: {} cases in {:.2f} s, {} rows -> {}\n", file, results.size(), seconds, rows.size(),
                           out_dir);
  print_summary(rows, std::cout);
  return any_failure(rows) ? kExitFail : 0;
}

int verify_command(const MatrixCommandOptions& options) {
  MatrixRun run;
  if (const int code = run_matrix_command(options, "verify", run); code != 0) return code;
  write_report_folder(run, options.out_dir, "demcheck verify");
  return finish_matrix_command(options, run);
}

int nightly_command(const MatrixCommandOptions& options, const std::string& db_path) {
  // The database is checked before anything runs: a bad file costs seconds, not the whole night.
  std::optional<HistoryDb> db;
  try {
    db.emplace(db_path);
  } catch (const HistoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  MatrixRun run;
  if (const int code = run_matrix_command(options, "nightly", run); code != 0) return code;
  if (!options.mutation_check.empty()) {
    std::vector<std::string> arguments;
    if (options.solver_only) arguments.push_back("--solver-only");
    if (!options.codes.empty()) {
      std::string list;
      for (const std::string& c : options.codes) list += (list.empty() ? "" : ",") + c;
      arguments.insert(arguments.end(), {"--codes", list});
    }
    constexpr double kMutationTimeoutSeconds = 12 * 3600.0;  // a night
    const std::vector<Row> rows = mutation_rows(options.mutation_check, arguments, options.out_dir, kMutationTimeoutSeconds);
    run.rows.insert(run.rows.end(), rows.begin(), rows.end());
  }
  write_report_folder(run, options.out_dir, "demcheck nightly");
  long id = 0;
  try {
    id = db->store_run(run.info, run.rows, report_files(options.out_dir));
  } catch (const HistoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << fmt::format("stored as run {} in {}\n", id, db_path);
  return finish_matrix_command(options, run);
}

}  // namespace demcheck
