// demcheck: run two-body DEM validation scenarios and write divergence tables.
//   demcheck run FILE.toml --out DIR        one scenario: trajectories, observables, its table
//   demcheck verify [--out DIR]             every bundled scenario: the table and the report
//   demcheck nightly --db PATH              verify plus the nightly sweeps, stored in the history
//   demcheck history --db PATH              the stored runs
//   demcheck diff A B --db PATH [--html F]  what changed between two stored runs
//   demcheck report --run ID --db PATH      re-render a stored run
//   demcheck bench [--scaling] [--json F]   many-body throughput against LAMMPS on one deck
// Exit codes: 0 all rows pass (or are reported), 1 a row failed or a regression, 2 bad input.
// The commands themselves are in harness/cli/commands_*.cpp.
#include <CLI/CLI.hpp>

#include <iostream>

#include "harness/run/code_registry.h"
#include "harness/cli/commands.h"
#include "harness/scenario/data_dir.h"
#include "harness/report/case_outputs.h"
#include "harness/run/run_cases.h"

using namespace demcheck;

namespace {

// The names --codes and --code accept, from the registry of codes.
std::vector<std::string> code_choices() {
  std::vector<std::string> names;
  for (const demcheck::ReferenceCode& code : demcheck::registered_codes())
    if (names.empty() || names.back() != code.name) names.push_back(code.name);
  return names;
}

std::vector<std::string> live_code_choices() {
  std::vector<std::string> names{"solver"};
  for (const demcheck::ReferenceCode& code : demcheck::reference_codes())
    if (names.back() != code.name) names.push_back(code.name);
  return names;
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
  RunCommandOptions run_options;
  run->add_option("--code", run_options.code, "solver (default) or a reference code: " + code_names(true))
      ->check(CLI::IsMember(live_code_choices()));
  run->add_option("--mpi", run_options.mpi_ranks, "with --code lammps: run lmp under mpirun -np N")
      ->check(CLI::PositiveNumber);
  run->add_option("--timeout", run_options.timeout_seconds, "seconds per reference process (default 3600)")
      ->check(CLI::PositiveNumber);

  MatrixCommandOptions verify_options;
  verify_options.out_dir = "reports/verify";
  auto add_matrix_options = [](CLI::App* command, MatrixCommandOptions& o) {
    command->add_option("--scenarios", o.scenario_dir, "folder of scenario files (default: the bundled ones)")
        ->check(CLI::ExistingDirectory);
    command->add_flag("--require-all", o.require_all,
                      "fail if a reference code (" + code_names(true) + ") is not installed, instead of reporting it "
                      "unavailable");
    command->add_flag("--solver-only", o.solver_only, "run the solver and the closed forms only");
    command->add_flag("--many-body-solver", o.many_body_solver,
                      "run the solver through its many-body path (neighbour list, parallel force loop); "
                      "test 5's box stays on the two-body path");
    command->add_option("--codes", o.codes, "run only these reference codes (" + code_names() + ")")
        ->delimiter(',')
        ->check(CLI::IsMember(code_choices()));
    command->add_option("--timeout", o.timeout_seconds, "seconds per reference process (default 300)")
        ->check(CLI::PositiveNumber);
  };
  CLI::App* verify = app.add_subcommand("verify", "run every bundled scenario through the solver and every "
                                                  "reference code; write the divergence table and the report "
                                                  "(index.html, results.json, results.md, junit.xml, plots); "
                                                  "exit 1 if any row fails");
  verify->add_option("--out", verify_options.out_dir, "output folder (default reports/verify)");
  add_matrix_options(verify, verify_options);
  verify->add_flag("--invariance", verify_options.invariance,
                   "also rerun every two-body case swapped, rotated and boosted through every code, each held to its "
                   "untransformed run (nightly always does)");

  MatrixCommandOptions nightly_options = verify_options;
  nightly_options.out_dir = "reports/nightly";
  std::string db_path;
  CLI::App* nightly = app.add_subcommand("nightly", "verify plus the nightly sweeps (a dt sweep per test with the "
                                                    "observed order, finer angle sweeps near the threshold); the run "
                                                    "is stored in the history database");
  nightly->add_option("--db", db_path, "history database (SQLite; created if missing)")->required();
  nightly->add_option("--out", nightly_options.out_dir, "report folder (default reports/nightly)");
  add_matrix_options(nightly, nightly_options);
  nightly->add_option("--mutation", nightly_options.mutation_check,
                      "also run this mutation check (tools/mutation-check of a source checkout; hours) and store "
                      "its score as rows of test \"mutation\"")
      ->check(CLI::ExistingFile);

  CLI::App* history = app.add_subcommand("history", "list the stored runs: id, time, commit, counts by status");
  history->add_option("--db", db_path, "history database")->required()->check(CLI::ExistingFile);

  long run_a = 0, run_b = 0;
  std::string html_path;
  CLI::App* diff = app.add_subcommand("diff", "rows that moved beyond their tolerance, new and fixed failures, rows "
                                              "that appeared or vanished between two stored runs; exit 1 on a "
                                              "regression");
  diff->add_option("RUN_A", run_a, "the earlier run id")->required();
  diff->add_option("RUN_B", run_b, "the later run id")->required();
  diff->add_option("--db", db_path, "history database")->required()->check(CLI::ExistingFile);
  diff->add_option("--html", html_path, "also write the diff as an HTML page with both runs' pictures");

  ReportCommandOptions report_options;
  CLI::App* report = app.add_subcommand("report", "re-render a stored run (HTML, Markdown, pictures) without "
                                                  "rerunning anything");
  report->add_option("--run", report_options.run, "run id")->required();
  report->add_option("--db", report_options.db_path, "history database")->required()->check(CLI::ExistingFile);
  report->add_option("--out", report_options.out_dir, "output folder (default reports/run-ID)");
  report->add_flag("--only-failing", report_options.only_failing, "rows with status fail or failed only");
  report->add_option("--test", report_options.test, "only this test (e.g. rolling)");
  report->add_option("--code", report_options.code, "only this code (e.g. lammps, or \"lammps (naive)\")");

  BenchOptions bench_options;
  CLI::App* bench = app.add_subcommand("bench", "throughput of the solver's many-body path against LAMMPS on one deck "
                                                "(10,000 glass beads): particle-steps per second, contacts per "
                                                "particle, kinetic energy of both, ratios and speed-ups");
  bench->add_option("--particles", bench_options.particles, "spheres (default 10000)")->check(CLI::PositiveNumber);
  bench->add_option("--steps", bench_options.steps, "time steps (default 2000)")->check(CLI::PositiveNumber);
  bench->add_option("--thermo", bench_options.thermo_every, "kinetic energy every this many steps (default 200)")
      ->check(CLI::PositiveNumber);
  bench->add_option("--threads", bench_options.threads, "solver threads and LAMMPS ranks to run (default 1,2)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  bench->add_flag("!--no-lammps", bench_options.lammps, "the solver only");
  bench->add_option("--repeat", bench_options.repeat, "runs per figure, the fastest kept (default 3)")
      ->check(CLI::PositiveNumber);
  bench->add_option("--rolling-friction", bench_options.rolling_friction, "mu_r of the beads (default 0.09)")
      ->check(CLI::NonNegativeNumber);
  bench->add_option("--lanes", bench_options.lanes,
                    "solver sphere pairs computed at once: 1, 2, 4 or 8 (default: the widest this CPU runs)")
      ->check(CLI::IsMember({1, 2, 4, 8}));
  bench->add_flag("--scaling", bench_options.scaling, "also 1k, 10k and 100k spheres: cost per particle-step");
  bench->add_option("--json", bench_options.json_path, "write the figures as JSON");
  bench->add_option("--work", bench_options.work_dir, "folder for the LAMMPS decks and logs (default reports/bench)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run) {
      run_options.file = file;
      run_options.out_dir = run_out;
      run_options.threads = threads;
      return run_command(run_options);
    }
    // verify and nightly default to the bundled scenarios, found at run time (data_dir.h)
    MatrixCommandOptions& matrix_options = *nightly ? nightly_options : verify_options;
    if ((*nightly || *verify) && matrix_options.scenario_dir.empty()) {
      try {
        matrix_options.scenario_dir = bundled_scenario_dir();
      } catch (const DataDirError& e) {
        std::cerr << "demcheck: " << e.what() << "\n";
        return kExitBadInput;
      }
    }
    if (*nightly) {
      nightly_options.threads = threads;
      return nightly_command(nightly_options, db_path);
    }
    if (*history) return history_command(db_path);
    if (*diff) return diff_command(db_path, run_a, run_b, html_path);
    if (*report) return report_command(report_options);
    if (*bench) return bench_command(bench_options);
    verify_options.threads = threads;
    return verify_command(verify_options);
  } catch (const std::exception& e) {
    std::cerr << "demcheck: " << e.what() << "\n";
    return kExitFail;
  }
}
