// Internal to the history database: RAII around SQLite's prepared statements and transactions,
// failures as HistoryError naming the file. Used by history_open.cpp and history_db.cpp only.
#pragma once

#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <string>

#include "harness/history/history.h"

namespace demcheck::history_detail {

// A failed SQLite call; `code` (the primary result code) lets the opener tell a file that is not
// a database from other failures.
struct SqliteFailure : HistoryError {
  SqliteFailure(const std::string& what, int code) : HistoryError(what), code(code) {}
  int code;
};

[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  throw HistoryError(path + ": " + what);
}

[[noreturn]] inline void fail_sqlite(sqlite3* db, const std::string& path, const std::string& doing,
                                     int rc) {
  throw SqliteFailure(path + ": " + doing + ": " + sqlite3_errmsg(db), rc & 0xff);
}

// A prepared statement, finalized on scope exit. Parameters are 1-based, columns 0-based.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const char* sql) : db_(db), path_(path) {
    int rc = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
    if (rc != SQLITE_OK) fail_sqlite(db, path, std::string("preparing \"") + sql + "\"", rc);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, const std::string& text) {
    check(
        sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
  }
  // NaN is stored as NULL (SQL has no NaN); infinities are stored as REAL.
  void bind(int i, double x) {
    check(std::isnan(x) ? sqlite3_bind_null(stmt_, i) : sqlite3_bind_double(stmt_, i, x));
  }
  void bind(int i, long x) { check(sqlite3_bind_int64(stmt_, i, x)); }
  void bind_blob(int i, const std::string& bytes) {
    check(sqlite3_bind_blob64(stmt_, i, bytes.data(), bytes.size(), SQLITE_TRANSIENT));
  }
  // True while there is a row to read.
  bool step() {
    int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail_sqlite(db_, path_, std::string("running \"") + sqlite3_sql(stmt_) + "\"", rc);
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  std::string text(int col) {
    const unsigned char* p = sqlite3_column_text(stmt_, col);
    return p ? std::string(reinterpret_cast<const char*>(p), sqlite3_column_bytes(stmt_, col)) : "";
  }
  double real(int col) {
    return sqlite3_column_type(stmt_, col) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                          : sqlite3_column_double(stmt_, col);
  }
  long integer(int col) { return static_cast<long>(sqlite3_column_int64(stmt_, col)); }
  std::string blob(int col) {
    const void* p = sqlite3_column_blob(stmt_, col);  // NULL for an empty blob
    return p ? std::string(static_cast<const char*>(p), sqlite3_column_bytes(stmt_, col)) : "";
  }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) fail_sqlite(db_, path_, "binding a parameter", rc);
  }
  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* stmt_ = nullptr;
};

// Statements without values (schema, transaction control).
inline void exec(sqlite3* db, const std::string& path, const std::string& sql) {
  int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail_sqlite(db, path, "running \"" + sql + "\"", rc);
}

// BEGIN IMMEDIATE takes the write lock up front (waiting up to the busy timeout), so a transaction
// never fails half-way for want of a lock; rolled back unless committed.
class Transaction {
 public:
  Transaction(sqlite3* db, const std::string& path) : db_(db), path_(path) {
    exec(db, path, "BEGIN IMMEDIATE");
  }
  ~Transaction() {
    if (!committed_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    exec(db_, path_, "COMMIT");
    committed_ = true;
  }

 private:
  sqlite3* db_;
  const std::string& path_;
  bool committed_ = false;
};

}  // namespace demcheck::history_detail
