// The nightly history: every run's RunInfo, divergence table and kept files in one SQLite file,
// and the diff of two runs (what moved, what newly fails, what got fixed, what went missing).
//
// The file is the contract between nightly runs across months, so it is validated on open (an
// SQLite file that demcheck wrote, with the schema this build reads) and every run is stored in one
// transaction: an interrupted run leaves either the complete run or nothing. WAL journal mode and a
// busy timeout let two nightly runs share the file: the second waits for the first's commit.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "demcheck/core/results.h"
#include "harness/report/run_info.h"

struct sqlite3;

namespace demcheck {

// The schema this build reads and writes (PRAGMA user_version and meta.schema). Bump it on any
// change to the tables; old files are then refused with a message, never converted silently.
constexpr int history_schema = 1;

// Every failure of the history database. The message names the database file and what is wrong.
struct HistoryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file kept with a run, e.g. path "data/rolling/lammps/hertz_v0_1.csv"; content is the bytes.
struct StoredFile {
  std::string path;
  std::string content;
};

struct RunSummary {
  long id = 0;
  RunInfo info;
  std::map<std::string, int> counts_by_status;  // e.g. {"pass": 512, "info": 80}
};

// RAII around one SQLite connection. Not copyable; movable.
class HistoryDb {
 public:
  // Opens PATH, or creates it with the schema when it does not exist or is empty. Throws
  // HistoryError when PATH is not an SQLite file, is another program's database, was written by
  // another schema, or its folder does not exist.
  explicit HistoryDb(const std::string& path);
  ~HistoryDb();
  HistoryDb(const HistoryDb&) = delete;
  HistoryDb& operator=(const HistoryDb&) = delete;
  HistoryDb(HistoryDb&& other) noexcept;
  HistoryDb& operator=(HistoryDb&& other) noexcept;

  // Stores the run, its rows (in this order) and files in ONE transaction; returns the run's id.
  // Waits up to the busy timeout for another writer. Throws HistoryError (nothing stored).
  long store_run(const RunInfo& info, const std::vector<Row>& rows,
                 const std::vector<StoredFile>& files);

  std::vector<RunSummary> list_runs() const;  // oldest first
  // The three below throw HistoryError "FILE: no run with id N; runs: 1..7" for a missing id.
  RunSummary run(long id) const;
  std::vector<Row> rows(long id) const;  // stored order; NaN (stored as NULL) reads back as NaN
  std::vector<StoredFile> files(long id) const;  // stored order

  // SQLite's PRAGMA integrity_check: "ok", or its list of problems one per line.
  std::string integrity_check() const;
  const std::string& path() const { return path_; }

 private:
  void require_run(long id) const;
  std::string path_;
  sqlite3* db_ = nullptr;
};

struct RowChange {
  Row before;              // the row in run A (default-constructed when has_before is false)
  Row after;               // the row in run B
  std::string why;         // e.g. "moved by 3.2e-3 > tol 1e-3 (abs)"
  bool has_before = true;  // false for a row that is new in B (a new failure with no row in A)
};

// Rows are matched on (test, case, model, code, variant, metric, reference); a key that occurs
// more than once in a run is matched occurrence by occurrence, in order. Each matched pair lands
// in exactly one place, checked in this order: new_failures, fixed, lost, gained, moved, then the
// counters. A row only in B lands in new_failures when it fails, else in appeared.
struct RunDiff {
  std::vector<RowChange> moved;         // asserted (finite tol in A or B) and moved beyond tol
  std::vector<RowChange> new_failures;  // fail/failed in B, not in A (or absent from A)
  std::vector<RowChange> fixed;         // fail/failed in A; pass/expected_divergence/info in B
  std::vector<RowChange> lost;    // a result in A (any status but unavailable); unavailable in B
  std::vector<RowChange> gained;  // unavailable in A; a result (not a failure) in B
  std::vector<Row> appeared;      // in B only (and not failing)
  std::vector<Row> vanished;      // in A only
  long unchanged = 0;
  long moved_info = 0;  // info rows (not asserted) whose value changed: counted, not regressions

  // new_failures, moved or lost non-empty, or a row that passed in A vanished.
  bool regression() const;
};

// "Moved", for an asserted pair: with tol_kind "abs", |value_B - value_A| > tol; with "rel",
// |value_B - value_A| > tol * |expected_B| (|value_A| when expected_B is 0 or not finite). The tol
// and tol_kind are B's, or A's when B's tol is NaN. NaN on exactly one side counts as moved.
RunDiff diff_runs(const std::vector<Row>& a, const std::vector<Row>& b);

// Plain text for the terminal: a summary line, then the non-empty sections in the order of
// RunDiff, one line per row: "test case model code (variant) metric reference: A -> B (why)".
std::string diff_text(const RunDiff& d, long run_a, long run_b);
// The same as Markdown: a summary, then one table per non-empty section.
std::string diff_markdown(const RunDiff& d, long run_a, long run_b);
// One line per run: id, started_at, commit (12 characters), host, kind, wall seconds, counts.
std::string history_text(const std::vector<RunSummary>& runs);

}  // namespace demcheck
