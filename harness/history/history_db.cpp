// The history database: storing a run in one transaction, reading runs back. Every value goes
// through a bound parameter of a prepared statement. Opening and validating: history_open.cpp.
#include "harness/history/history.h"

#include "harness/history/history_sqlite.h"

namespace demcheck {
namespace {

using namespace history_detail;

Row row_from(Statement& s) {
  Row r;
  r.test = s.text(0);
  r.case_label = s.text(1);
  r.model = s.text(2);
  r.code = s.text(3);
  r.variant = s.text(4);
  r.metric = s.text(5);
  r.reference = s.text(6);
  r.value = s.real(7);
  r.expected = s.real(8);
  r.abs_err = s.real(9);
  r.rel_err = s.real(10);
  r.tol = s.real(11);
  r.tol_kind = s.text(12);
  r.status = s.text(13);
  r.note = s.text(14);
  return r;
}

RunInfo info_from(const std::string& path, long id, const std::string& info_json) {
  try {
    return run_info_from_json(nlohmann::json::parse(info_json));
  } catch (const nlohmann::json::exception& e) {
    fail(path, "run " + std::to_string(id) + ": unreadable info_json: " + e.what());
  }
}

}  // namespace

long HistoryDb::store_run(const RunInfo& info, const std::vector<Row>& rows,
                          const std::vector<StoredFile>& files) {
  Transaction tx(db_, path_);
  long id = 0;
  {
    Statement run(db_, path_,
                  "INSERT INTO runs(kind, started_at, commit_id, host, wall_seconds, info_json) "
                  "VALUES(?1, ?2, ?3, ?4, ?5, ?6)");
    run.bind(1, info.kind);
    run.bind(2, info.started_at);
    run.bind(3, info.commit);
    run.bind(4, info.host);
    run.bind(5, info.wall_seconds);
    // A stray byte in a code's version string must not lose the night's run: replaced, not thrown.
    run.bind(6, to_json(info).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    run.step();
    id = static_cast<long>(sqlite3_last_insert_rowid(db_));

    Statement row(db_, path_,
                  "INSERT INTO rows(run_id, seq, test, case_label, model, code, variant, metric, "
                  "reference, value, expected, abs_err, rel_err, tol, tol_kind, status, note) "
                  "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, "
                  "?17)");
    long seq = 0;
    for (const Row& r : rows) {
      row.bind(1, id);
      row.bind(2, seq++);
      row.bind(3, r.test);
      row.bind(4, r.case_label);
      row.bind(5, r.model);
      row.bind(6, r.code);
      row.bind(7, r.variant);
      row.bind(8, r.metric);
      row.bind(9, r.reference);
      row.bind(10, r.value);
      row.bind(11, r.expected);
      row.bind(12, r.abs_err);
      row.bind(13, r.rel_err);
      row.bind(14, r.tol);
      row.bind(15, r.tol_kind);
      row.bind(16, r.status);
      row.bind(17, r.note);
      row.step();
      row.reset();
    }

    Statement file(db_, path_, "INSERT INTO files(run_id, path, content) VALUES(?1, ?2, ?3)");
    for (const StoredFile& f : files) {
      file.bind(1, id);
      file.bind(2, f.path);
      file.bind_blob(3, f.content);
      file.step();
      file.reset();
    }
  }
  tx.commit();
  return id;
}

std::vector<RunSummary> HistoryDb::list_runs() const {
  std::vector<RunSummary> runs;
  std::map<long, size_t> index;
  Statement s(db_, path_, "SELECT id, info_json FROM runs ORDER BY id");
  while (s.step()) {
    RunSummary summary;
    summary.id = s.integer(0);
    summary.info = info_from(path_, summary.id, s.text(1));
    index[summary.id] = runs.size();
    runs.push_back(std::move(summary));
  }
  Statement counts(db_, path_, "SELECT run_id, status, COUNT(*) FROM rows GROUP BY run_id, status");
  while (counts.step()) {
    auto it = index.find(counts.integer(0));
    if (it != index.end())
      runs[it->second].counts_by_status[counts.text(1)] = static_cast<int>(counts.integer(2));
  }
  return runs;
}

void HistoryDb::require_run(long id) const {
  Statement s(db_, path_, "SELECT 1 FROM runs WHERE id = ?1");
  s.bind(1, id);
  if (s.step()) return;
  Statement range(db_, path_, "SELECT COUNT(*), MIN(id), MAX(id) FROM runs");
  range.step();
  const std::string runs = range.integer(0) == 0 ? "it has no runs yet"
                                                 : "runs: " + std::to_string(range.integer(1)) +
                                                       ".." + std::to_string(range.integer(2));
  fail(path_, "no run with id " + std::to_string(id) + "; " + runs);
}

RunSummary HistoryDb::run(long id) const {
  require_run(id);
  RunSummary summary;
  summary.id = id;
  Statement s(db_, path_, "SELECT info_json FROM runs WHERE id = ?1");
  s.bind(1, id);
  s.step();
  summary.info = info_from(path_, id, s.text(0));
  Statement counts(db_, path_,
                   "SELECT status, COUNT(*) FROM rows WHERE run_id = ?1 GROUP BY status");
  counts.bind(1, id);
  while (counts.step())
    summary.counts_by_status[counts.text(0)] = static_cast<int>(counts.integer(1));
  return summary;
}

std::vector<Row> HistoryDb::rows(long id) const {
  require_run(id);
  Statement s(db_, path_,
              "SELECT test, case_label, model, code, variant, metric, reference, value, expected, "
              "abs_err, rel_err, tol, tol_kind, status, note FROM rows WHERE run_id = ?1 "
              "ORDER BY seq");
  s.bind(1, id);
  std::vector<Row> rows;
  while (s.step()) rows.push_back(row_from(s));
  return rows;
}

std::vector<StoredFile> HistoryDb::files(long id) const {
  require_run(id);
  Statement s(db_, path_, "SELECT path, content FROM files WHERE run_id = ?1 ORDER BY rowid");
  s.bind(1, id);
  std::vector<StoredFile> files;
  while (s.step()) files.push_back({s.text(0), s.blob(1)});
  return files;
}

std::string HistoryDb::integrity_check() const {
  Statement s(db_, path_, "PRAGMA integrity_check");
  std::string out;
  while (s.step()) {
    if (!out.empty()) out += "\n";
    out += s.text(0);
  }
  return out;
}

}  // namespace demcheck
