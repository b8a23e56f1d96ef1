// Progress of a long run: cases done of total per code, elapsed time and an estimate of what is left.
// On a terminal one line is redrawn in place; otherwise a plain line is printed every few seconds.
// Thread-safe: workers call done() as their jobs finish.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace demcheck {

class Progress {
 public:
  // `out` is usually stderr; `interactive` redraws one line (a terminal), else plain lines every
  // `period_seconds`. Nothing is printed for runs shorter than `quiet_seconds`.
  Progress(std::FILE* out, bool interactive, double period_seconds = 10.0, double quiet_seconds = 2.0);

  // Announces a job before the run: `code` label, its case count and estimated cost (any unit).
  void expect(const std::string& code, std::size_t cases, double cost);
  // A job of `code` finished.
  void done(const std::string& code, std::size_t cases, double cost);
  // The final line (only if something was printed before).
  void finish();

  // The status line, e.g. "[ 41 s] 612/1391 cases (44%), ~52 s left | solver 512/512 lammps 100/420 ..."
  std::string line() const;

 private:
  void print_locked(bool final_line);
  double elapsed() const;

  std::FILE* out_;
  bool interactive_;
  double period_;
  double quiet_;
  std::chrono::steady_clock::time_point start_;
  double last_print_ = -1.0;
  bool printed_ = false;
  mutable std::mutex lock_;
  std::vector<std::string> order_;
  std::map<std::string, std::pair<std::size_t, std::size_t>> cases_;  // code -> (done, total)
  double cost_done_ = 0.0, cost_total_ = 0.0;
};

// True when `stream` is a terminal.
bool is_terminal(std::FILE* stream);

}  // namespace demcheck
