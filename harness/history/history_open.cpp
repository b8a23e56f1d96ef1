// Opening the history database: a clear message for a missing folder, a file that is not SQLite,
// another program's database or another schema; creating the schema in an empty file.
#include "harness/history/history.h"

#include <chrono>
#include <filesystem>
#include <thread>
#include <utility>

#include "harness/history/history_sqlite.h"

namespace demcheck {
namespace {

using namespace history_detail;

// A second nightly run on the same file waits this long for the first one's commit.
constexpr int busy_timeout_ms = 60'000;
constexpr auto open_retry_pause = std::chrono::milliseconds(10);
constexpr const char* application_name = "demcheck-history";

// No values in here: the schema only. `rows` is an SQLite keyword that is allowed as a name.
constexpr const char* schema_sql = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE runs(id INTEGER PRIMARY KEY, kind TEXT, started_at TEXT, commit_id TEXT, host TEXT,
                  wall_seconds REAL, info_json TEXT);
CREATE TABLE rows(run_id INTEGER NOT NULL REFERENCES runs(id), seq INTEGER NOT NULL, test TEXT,
                  case_label TEXT, model TEXT, code TEXT, variant TEXT, metric TEXT,
                  reference TEXT, value REAL, expected REAL, abs_err REAL, rel_err REAL, tol REAL,
                  tol_kind TEXT, status TEXT, note TEXT);
CREATE INDEX rows_by_run ON rows(run_id, seq);
CREATE TABLE files(run_id INTEGER NOT NULL REFERENCES runs(id), path TEXT, content BLOB);
CREATE INDEX files_by_run ON files(run_id);
)sql";

const std::vector<std::string> required_tables = {"meta", "runs", "rows", "files"};

// A clear message before SQLite's "unable to open database file".
void check_location(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw HistoryError("history database: the path is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail(path, "is a folder, not a database file");
  fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec))
    fail(path, "cannot open or create the history database: folder " + folder.string() +
                   (fs::exists(folder, ec) ? " is not a folder" : " does not exist"));
}

std::vector<std::string> table_names(sqlite3* db, const std::string& path) {
  Statement s(db, path,
              "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
              "ORDER BY name");
  std::vector<std::string> names;
  while (s.step()) names.push_back(s.text(0));
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  for (const std::string& n : names)
    if (n == name) return true;
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

int user_version(sqlite3* db, const std::string& path) {
  Statement s(db, path, "PRAGMA user_version");
  return s.step() ? static_cast<int>(s.integer(0)) : 0;
}

// An empty file becomes a history database. Checked again under the write lock: a second nightly
// run may be creating it at the same moment.
void create_schema(sqlite3* db, const std::string& path) {
  exec(db, path, "PRAGMA journal_mode = WAL");  // persistent: stored in the file
  Transaction tx(db, path);
  if (!table_names(db, path).empty()) return;  // the other run won; rolled back (nothing done)
  exec(db, path, schema_sql);
  Statement meta(db, path, "INSERT INTO meta(key, value) VALUES(?1, ?2)");
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"application", application_name},
        {"schema", std::to_string(history_schema)}}) {
    meta.bind(1, key);
    meta.bind(2, value);
    meta.step();
    meta.reset();
  }
  // A PRAGMA takes no bound parameters; the value is this build's constant.
  exec(db, path, "PRAGMA user_version = " + std::to_string(history_schema));
  tx.commit();
}

std::string meta_value(sqlite3* db, const std::string& path, const std::string& key) {
  Statement s(db, path, "SELECT value FROM meta WHERE key = ?1");
  s.bind(1, key);
  return s.step() ? s.text(0) : "";
}

// Refuses anything but a complete database of this schema, saying what to do about it.
void validate(sqlite3* db, const std::string& path, const std::vector<std::string>& tables) {
  const std::string foreign = "not a demcheck history database (";
  if (!contains(tables, "meta"))
    fail(path, foreign + "it has tables " + joined(tables) + "; no demcheck meta table)");
  std::string application;
  try {
    application = meta_value(db, path, "application");
  } catch (const SqliteFailure& e) {  // e.g. "no such column: key"; a busy file is retried
    if (e.code != SQLITE_ERROR) throw;
    fail(path, foreign + "its meta table is not demcheck's: " + e.what() + ")");
  }
  if (application != application_name)
    fail(path, foreign + "its meta table says application '" + application + "', not '" +
                   application_name + "')");
  const int schema = user_version(db, path);
  const std::string ours = "this demcheck reads schema " + std::to_string(history_schema);
  if (schema < history_schema)
    fail(path,
         "written by schema " + std::to_string(schema) + "; " + ours +
             " and does not convert old databases: keep the old file for the demcheck that "
             "wrote it, and start a new database (another file name, or move this one aside)");
  if (schema > history_schema)
    fail(path, "written by schema " + std::to_string(schema) + "; " + ours +
                   ": read it with the newer demcheck that wrote it, or start a new database "
                   "(another file name) for this one");
  if (meta_value(db, path, "schema") != std::to_string(schema))
    fail(path, "damaged: meta says schema '" + meta_value(db, path, "schema") +
                   "' but PRAGMA user_version says " + std::to_string(schema) +
                   "; restore it from a backup or start a new database");
  std::vector<std::string> missing;
  for (const std::string& t : required_tables)
    if (!contains(tables, t)) missing.push_back(t);
  if (!missing.empty())
    fail(path, "damaged: the demcheck history database has no table " + joined(missing) +
                   "; restore it from a backup or start a new database");
}

void open_schema(sqlite3* db, const std::string& path) {
  std::vector<std::string> tables;
  try {
    tables = table_names(db, path);  // the first read of the file
  } catch (const SqliteFailure& e) {
    if (e.code == SQLITE_NOTADB)
      fail(path, std::string("not an SQLite database (") + sqlite3_errstr(SQLITE_NOTADB) + ")");
    throw;
  }
  if (tables.empty()) {
    create_schema(db, path);
    tables = table_names(db, path);
  }
  validate(db, path, tables);
  // A copy made with journal_mode=DELETE, say: back to WAL, so readers never block the writer.
  Statement mode(db, path, "PRAGMA journal_mode");
  if (mode.step() && mode.text(0) != "wal") exec(db, path, "PRAGMA journal_mode = WAL");
}

// Switching an empty file to WAL while another process creates the same database can fail with
// SQLITE_BUSY at once, without SQLite's busy handler; opening is idempotent, so wait and retry.
void open_schema_waiting(sqlite3* db, const std::string& path) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(busy_timeout_ms);
  for (;;) {
    try {
      return open_schema(db, path);
    } catch (const SqliteFailure& e) {
      const bool busy = e.code == SQLITE_BUSY || e.code == SQLITE_LOCKED;
      if (!busy || std::chrono::steady_clock::now() > deadline) throw;
    }
    std::this_thread::sleep_for(open_retry_pause);
  }
}

}  // namespace

HistoryDb::HistoryDb(const std::string& path) : path_(path) {
  check_location(path);
  int rc = sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    std::string why = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    fail(path, "cannot open or create the history database: " + why);
  }
  try {
    sqlite3_busy_timeout(db_, busy_timeout_ms);
    open_schema_waiting(db_, path_);
  } catch (...) {  // the destructor does not run for a constructor that throws
    sqlite3_close(db_);
    throw;
  }
}

HistoryDb::~HistoryDb() { sqlite3_close(db_); }

HistoryDb::HistoryDb(HistoryDb&& other) noexcept
    : path_(std::move(other.path_)), db_(std::exchange(other.db_, nullptr)) {}

HistoryDb& HistoryDb::operator=(HistoryDb&& other) noexcept {
  if (this != &other) {
    sqlite3_close(db_);
    path_ = std::move(other.path_);
    db_ = std::exchange(other.db_, nullptr);
  }
  return *this;
}

}  // namespace demcheck
