// The seam every reference code plugs into. A reference turns a group of cases (one scenario, one
// model: a whole sweep) into one RunOutput per case, running one process per group.
// RunOutput::status is "ok", "unavailable" (the code cannot express the case, or its binary is
// missing: `log` gives the reason) or "failed" (crash, non-zero exit, timeout, unparsable output:
// `log` names the kept log and input files).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "demcheck/core/capabilities.h"
#include "demcheck/core/case.h"
#include "demcheck/core/recorded.h"
#include "demcheck/core/run_output.h"

namespace demcheck {

struct ReferenceContext {
  std::string work_dir;             // a folder of this group's own: inputs, logs and outputs stay here
  double timeout_seconds = 300.0;   // per process
  int mpi_ranks = 1;                // a code that can (LAMMPS) runs under `mpirun -np mpi_ranks`
};

using GroupRunner = std::function<std::vector<RunOutput>(const std::vector<Case>& group, const ReferenceContext&)>;

struct ReferenceCode {
  std::string name;                 // results.json "code", e.g. "lammps", "yade", "bullet"
  std::string variant;              // results.json "variant": "" for the standard mapping, e.g. "naive"
  std::string description;          // one line for the report, e.g. "the rigid-body limit"
  GroupRunner run_group;             // a live code: runs a group of cases
  // A recorded code instead (run_group empty): reads its recorded runs, matched to the scenarios'
  // cases, for the same table.
  std::function<std::vector<RecordedCase>(const std::vector<Scenario>&)> recorded;
  // What the code can express (an allow-list of case features, capabilities.h). The harness gives a
  // case that uses any other feature `unavailable`, with the reason, and never hands it to run_group.
  Capabilities capabilities;
  std::function<std::string()> version;  // the version string of the program or library used
  // "" when the code can run here, else why not (e.g. "lmp not found in PATH").
  std::function<std::string()> missing;
  // One group per scenario instead of one per model: for a code whose input barely depends on the
  // model (Bullet's rigid contact), so that it can run each distinct mapped input once.
  bool one_group_per_scenario = false;
  // What the code would run for a group, as text (a deck without its header line), or "" if it
  // cannot tell. Two variants of one code whose keys for a group are equal run it once: the second
  // takes the first's outputs, with a log line saying so (LAMMPS's naive mapping of Hooke is the
  // workaround's deck, line for line). Only a key equal in every byte counts.
  std::function<std::string(const std::vector<Case>&)> input_key;
  // Scheduling only (results never depend on it): a group is estimated to take start_seconds +
  // (its cases' steps) x case_step_seconds; the longest groups start first. Measured on a 2-core
  // machine; rough values are fine.
  double start_seconds = 0.0;
  double case_step_seconds = 1e-6;
};

}  // namespace demcheck
