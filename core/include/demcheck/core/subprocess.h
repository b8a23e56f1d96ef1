// Running an external program (a reference code) with a timeout, in a folder of its own.
#pragma once

#include <string>
#include <vector>

namespace demcheck {

struct ProcessResult {
  bool started = false;        // false: the program could not be executed (missing binary)
  bool timed_out = false;      // killed after the timeout
  int exit_code = -1;          // exit status, or -1 if killed by a signal / not started
  int signal = 0;              // the terminating signal, if any
  std::string log_path;        // stdout and stderr, merged
  double wall_seconds = 0.0;
};

// Runs argv[0] (looked up in PATH) with the given arguments in `work_dir`, stdout and stderr to
// `log_path`, extra environment entries ("NAME=value") added. After `timeout_seconds` the whole
// process group is killed (SIGTERM, then SIGKILL).
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& work_dir,
                          const std::string& log_path, double timeout_seconds,
                          const std::vector<std::string>& extra_environment = {});

// The full path of `program` found in PATH, or "" if it is not there.
std::string find_in_path(const std::string& program);

// One line describing a finished process for a `failed` row: exit code / signal / timeout and log.
std::string describe_failure(const ProcessResult& r, const std::string& what);

}  // namespace demcheck
