// The commands of the demcheck program (harness/cli/main.cpp parses the command line only).
// Exit codes: 0 all rows pass (or are reported), 1 a row failed or a regression, 2 bad input
// (a scenario file, a database, a run id: nothing written).
#pragma once

#include <string>
#include <vector>

namespace demcheck {

constexpr int kExitFail = 1;
constexpr int kExitBadInput = 2;

struct MatrixCommandOptions {
  std::string scenario_dir;          // folder of *.toml
  std::string out_dir;               // the report folder
  int threads = 1;
  bool require_all = false;          // unavailable reference codes fail the run
  bool solver_only = false;
  bool many_body_solver = false;  // the solver through its many-body path (ParticleSystem)
  std::vector<std::string> codes;    // only these reference codes; empty = all
  double timeout_seconds = 300.0;    // per reference process
  std::string mutation_check;        // nightly: tools/mutation-check to run and store; "" = none
  bool invariance = false;           // verify: also the invariance rows (harness/run/invariance.h); nightly always
};

// `demcheck run FILE --out DIR [--code lammps [--mpi N]]`: one scenario through the solver (or one
// reference code, LAMMPS under `mpirun -np N` with --mpi), per-case files and its table.
struct RunCommandOptions {
  std::string file, out_dir;
  int threads = 1;
  std::string code = "solver";       // or a reference code's name (lammps, yade, bullet)
  int mpi_ranks = 1;                 // LAMMPS only
  double timeout_seconds = 3600.0;
};
int run_command(const RunCommandOptions& options);

// `demcheck verify`: the whole matrix and the report folder (docs/report-data.md).
int verify_command(const MatrixCommandOptions& options);

// `demcheck nightly --db PATH`: the matrix with the nightly sweeps (sweep.nightly_ranges and the
// dt sweep of nightly.h), the report folder, and the run stored in the history database.
int nightly_command(const MatrixCommandOptions& options, const std::string& db_path);

// `demcheck history --db PATH`: one line per stored run.
int history_command(const std::string& db_path);

// `demcheck diff A B --db PATH [--html FILE]`: what moved, newly fails, got fixed, appeared or
// vanished from run A to run B; exit 1 on a regression. --html also writes the diff as a page with
// both runs' pictures side by side (their folders beside FILE).
int diff_command(const std::string& db_path, long run_a, long run_b, const std::string& html_path);

struct ReportCommandOptions {
  std::string db_path;
  long run = 0;
  std::string out_dir;               // default reports/run-<id>
  bool only_failing = false;         // rows with status fail or failed only
  std::string test;                  // only this test ("" = all)
  std::string code;                  // only this code ("" = all)
};

// `demcheck report --run ID --db PATH`: re-renders a stored run (HTML, Markdown, pictures) without
// running anything.
int report_command(const ReportCommandOptions& options);

struct BenchOptions {
  long particles = 10000;
  long steps = 2000;
  int thermo_every = 200;
  std::vector<int> threads{1, 2};    // solver threads and LAMMPS MPI ranks
  bool lammps = true;                // also run the deck through `lmp` (and `mpirun -np N lmp`)
  bool scaling = false;              // also 1k, 10k and 100k spheres
  int repeat = 3;                    // each figure is the fastest of this many runs
  double rolling_friction = 0.09;    // mu_r of the beads (physics.md sec. 8: the piling test's best fit)
  int lanes = 0;                     // solver sphere pairs at once (0: the widest this CPU runs)
  std::string json_path;             // write the figures as JSON
  std::string work_dir = "reports/bench";  // LAMMPS decks and logs
};

// `demcheck bench`: the throughput benchmark (commands_bench.cpp); exit 1 if a code failed, the
// solver's threads disagree in a bit, or the two codes do not simulate the same physics.
int bench_command(const BenchOptions& options);

}  // namespace demcheck
