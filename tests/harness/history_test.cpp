// The nightly history database: round trip, refusing files it must not touch, surviving a killed
// writer and a second writer. The diff of two runs: history_diff_test.cpp.
#include <gtest/gtest.h>

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <thread>

#include "harness/history/history.h"
#include "support/rows.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
// Big enough that storing it takes far longer than the few ms before the kill.
constexpr size_t crash_run_rows = 200'000;
constexpr size_t concurrent_run_rows = 50'000;

// A unique database path under the system temp folder, removed (with SQLite's side files) at the
// end of the test.
class TempDb {
 public:
  explicit TempDb(const std::string& name) {
    static std::atomic<int> counter{0};
    path_ = (fs::temp_directory_path() / ("demcheck_history_" + std::to_string(getpid()) + "_" +
                                          std::to_string(counter++) + "_" + name + ".sqlite"))
                .string();
    remove_all_files();
  }
  ~TempDb() { remove_all_files(); }
  const std::string& path() const { return path_; }

 private:
  void remove_all_files() {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path_ + suffix, ec);
  }
  std::string path_;
};

// A LAMMPS row measured against 1.0, its errors filled in.
test::RowBuilder measured_row(std::string test, std::string label, std::string metric, double value) {
  return test::make_row(std::move(test), std::move(label), std::move(metric), value)
      .code("lammps")
      .expected(1.0)
      .errors();
}

RunInfo make_info(const std::string& kind, const std::string& host) {
  RunInfo info;
  info.kind = kind;
  info.started_at = "2026-12-13T19:15:19Z";
  info.commit = "ae825f2b9c31d4e5f60718293a4b5c6d7e8f9012";
  info.host = host;
  info.wall_seconds = 143.25;
  return info;
}

// `n` passing rows, each with `tag` as its note (to tell two runs' rows apart).
std::vector<Row> many_rows(size_t n, const std::string& tag) {
  std::vector<Row> rows;
  rows.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    Row r = measured_row("stack", "n=" + std::to_string(i), "height", 1.0 + 1e-9 * i).tol(1e-6).status("pass");
    r.note = tag;
    rows.push_back(std::move(r));
  }
  return rows;
}

bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void expect_same_row(const Row& a, const Row& b) {
  EXPECT_EQ(a.test, b.test);
  EXPECT_EQ(a.case_label, b.case_label);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.code, b.code);
  EXPECT_EQ(a.variant, b.variant);
  EXPECT_EQ(a.metric, b.metric);
  EXPECT_EQ(a.reference, b.reference);
  EXPECT_TRUE(same_number(a.value, b.value)) << a.value << " vs " << b.value;
  EXPECT_TRUE(same_number(a.expected, b.expected)) << a.expected << " vs " << b.expected;
  EXPECT_TRUE(same_number(a.abs_err, b.abs_err)) << a.abs_err << " vs " << b.abs_err;
  EXPECT_TRUE(same_number(a.rel_err, b.rel_err)) << a.rel_err << " vs " << b.rel_err;
  EXPECT_TRUE(same_number(a.tol, b.tol)) << a.tol << " vs " << b.tol;
  EXPECT_EQ(a.tol_kind, b.tol_kind);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.note, b.note);
}

// Raw SQLite, to plant files that HistoryDb would never write.
void raw_sql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

// The first column of the first row, as text ("" when there is none).
std::string raw_query(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::string out;
  if (sqlite3_open(path.c_str(), &db) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW && sqlite3_column_text(s, 0))
      out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return out;
}

// The message of the HistoryError that opening `path` throws ("" when it opens).
std::string open_error(const std::string& path) {
  try {
    HistoryDb db(path);
  } catch (const HistoryError& e) {
    return e.what();
  }
  return "";
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(HistoryDb, RoundTripsRunInfoRowsAndFiles) {
  TempDb temp("roundtrip");
  RunInfo info = make_info("nightly", "ci-1");
  info.codes.push_back(
      {"lammps", "naive", "LAMMPS 29 Sep 2021 - Update 2", "the naive mapping", "", 26.125});
  info.codes.push_back({"yade", "", "", "YADE", "yade is not installed", 0.0});

  std::vector<Row> rows;
  rows.push_back(measured_row("rolling", "v0=1", "distance", 2.5484).tol(1e-3).status("pass"));
  Row missing = measured_row("rolling", "v0=1", "distance", nan).tol(nan).status("unavailable");
  missing.expected = nan;
  missing.abs_err = nan;
  missing.rel_err = nan;
  missing.code = "yade";
  missing.note = "yade is not installed";
  rows.push_back(missing);
  Row odd = measured_row("stack", "e=0.50", "height", inf).tol(0.01).status("fail");
  odd.variant = "naive";
  odd.tol_kind = "rel";
  odd.abs_err = -inf;
  odd.note = "it's \"quoted\"; DROP TABLE rows; -- \xc3\xa9 \xe2\x80\x94 \xe2\x9c\x93 \xe6\x97\xa5";
  rows.push_back(odd);
  rows.push_back(Row{});  // all strings empty, numbers 0

  std::vector<StoredFile> files = {
      {"data/rolling/lammps/hertz_v0_1.csv", "t,body,x\n0,sphere,1.5\n"},
      {"data/binary.bin", std::string("\0\x01\xff\0tail", 8)},
      {"data/empty.csv", ""}};

  long id = 0;
  {
    HistoryDb db(temp.path());
    id = db.store_run(info, rows, files);
  }
  HistoryDb db(temp.path());  // read back through a new connection: nothing cached
  RunSummary run = db.run(id);
  EXPECT_EQ(run.id, id);
  EXPECT_EQ(to_json(run.info), to_json(info));
  EXPECT_EQ(run.counts_by_status,
            (std::map<std::string, int>{{"", 1}, {"fail", 1}, {"pass", 1}, {"unavailable", 1}}));

  std::vector<Row> back = db.rows(id);
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    expect_same_row(back[i], rows[i]);
  }
  EXPECT_TRUE(std::isnan(back[1].value));
  EXPECT_TRUE(std::isinf(back[2].value) && back[2].value > 0);

  std::vector<StoredFile> files_back = db.files(id);
  ASSERT_EQ(files_back.size(), files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    EXPECT_EQ(files_back[i].path, files[i].path);
    EXPECT_EQ(files_back[i].content, files[i].content);
  }
  EXPECT_EQ(db.integrity_check(), "ok");
}

TEST(HistoryDb, ListsRunsOldestFirstWithCounts) {
  TempDb temp("list");
  HistoryDb db(temp.path());
  EXPECT_TRUE(db.list_runs().empty());
  std::vector<Row> rows = {
      measured_row("a", "1", "m", 1.0).tol(1e-3).status("pass"),
      measured_row("a", "2", "m", 2.0).tol(1e-3).status("fail"),
      measured_row("a", "3", "m", 3.0).tol(nan).status("info"),
      measured_row("a", "4", "m", 4.0).tol(1e-3).status("pass")};
  long first = db.store_run(make_info("verify", "first"), rows, {});
  long second = db.store_run(make_info("nightly", "second"), {}, {});
  long third = db.store_run(make_info("nightly", "third"), {rows[0]}, {});
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);

  std::vector<RunSummary> runs = db.list_runs();
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].id, first);
  EXPECT_EQ(runs[0].info.host, "first");
  EXPECT_EQ(runs[0].info.kind, "verify");
  EXPECT_EQ(runs[0].counts_by_status,
            (std::map<std::string, int>{{"fail", 1}, {"info", 1}, {"pass", 2}}));
  EXPECT_EQ(runs[1].info.host, "second");
  EXPECT_TRUE(runs[1].counts_by_status.empty());
  EXPECT_TRUE(db.rows(second).empty());  // a run with no rows is a run, not a missing id
  EXPECT_EQ(runs[2].counts_by_status, (std::map<std::string, int>{{"pass", 1}}));
}

TEST(HistoryDb, MissingRunIdNamesTheFileAndTheRange) {
  TempDb temp("missing");
  HistoryDb db(temp.path());
  try {
    db.run(1);
    FAIL() << "no error for a run in an empty database";
  } catch (const HistoryError& e) {
    EXPECT_NE(std::string(e.what()).find("no run with id 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no runs yet"), std::string::npos) << e.what();
  }
  for (int i = 0; i < 7; ++i) db.store_run(make_info("nightly", "h"), {}, {});
  const std::string expected = temp.path() + ": no run with id 9; runs: 1..7";
  for (auto read : {+[](const HistoryDb& d) { d.run(9); }, +[](const HistoryDb& d) { d.rows(9); },
                    +[](const HistoryDb& d) { d.files(9); }}) {
    try {
      read(db);
      FAIL() << "no error for a missing run";
    } catch (const HistoryError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

TEST(HistoryOpen, NewFileGetsTheSchemaInWalMode) {
  TempDb temp("new");
  { HistoryDb db(temp.path()); }
  EXPECT_EQ(raw_query(temp.path(), "SELECT value FROM meta WHERE key = 'application'"),
            "demcheck-history");
  EXPECT_EQ(raw_query(temp.path(), "SELECT value FROM meta WHERE key = 'schema'"),
            std::to_string(history_schema));
  EXPECT_EQ(raw_query(temp.path(), "PRAGMA user_version"), std::to_string(history_schema));
  EXPECT_EQ(raw_query(temp.path(), "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(raw_query(temp.path(),
                      "SELECT group_concat(name, ',') FROM (SELECT name FROM "
                      "sqlite_master WHERE type = 'table' ORDER BY name)"),
            "files,meta,rows,runs");
  EXPECT_EQ(raw_query(temp.path(),
                      "SELECT tbl_name FROM sqlite_master WHERE type = 'index' AND "
                      "name = 'rows_by_run'"),
            "rows");

  TempDb empty("empty_file");  // an existing empty file, e.g. from `touch`
  { std::ofstream touch(empty.path()); }
  { HistoryDb db(empty.path()); }
  EXPECT_EQ(raw_query(empty.path(), "PRAGMA user_version"), std::to_string(history_schema));
}

TEST(HistoryOpen, CorruptFileIsNotAnSQLiteDatabase) {
  TempDb temp("corrupt");
  std::mt19937 random(42);
  std::string bytes(8192, '\0');
  for (char& b : bytes) b = static_cast<char>(random());
  { std::ofstream(temp.path(), std::ios::binary) << bytes; }
  const std::string message = open_error(temp.path());
  EXPECT_EQ(message.rfind(temp.path() + ": not an SQLite database (", 0), 0u) << message;
  EXPECT_EQ(read_bytes(temp.path()), bytes);  // left exactly as it was
}

TEST(HistoryOpen, ForeignDatabaseIsRefusedAndLeftAlone) {
  TempDb temp("foreign");
  raw_sql(temp.path(), "CREATE TABLE orders(id); CREATE TABLE customers(name);");
  const std::string before = read_bytes(temp.path());
  const std::string message = open_error(temp.path());
  EXPECT_EQ(message, temp.path() +
                         ": not a demcheck history database (it has tables customers, "
                         "orders; no demcheck meta table)");
  EXPECT_EQ(read_bytes(temp.path()), before);  // no schema added, journal mode not changed

  TempDb other("other_meta");  // a meta table, but another program's
  raw_sql(other.path(),
          "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
          "INSERT INTO meta VALUES('application', 'photo-album');");
  const std::string other_message = open_error(other.path());
  EXPECT_NE(other_message.find("not a demcheck history database"), std::string::npos)
      << other_message;
  EXPECT_NE(other_message.find("photo-album"), std::string::npos) << other_message;
}

// A demcheck database whose schema number is `schema` (the tables are today's; only the number
// tells the reader it may not understand them).
void plant_schema(const std::string& path, int schema) {
  { HistoryDb db(path); }
  raw_sql(path, "UPDATE meta SET value = '" + std::to_string(schema) + "' WHERE key = 'schema';" +
                    "PRAGMA user_version = " + std::to_string(schema) + ";");
}

TEST(HistoryOpen, OlderAndNewerSchemasAreRefusedWithAdvice) {
  TempDb older("older");
  plant_schema(older.path(), history_schema - 1);
  const std::string old_message = open_error(older.path());
  const std::string old_start = older.path() + ": written by schema " +
                                std::to_string(history_schema - 1) +
                                "; this demcheck reads schema " + std::to_string(history_schema);
  EXPECT_EQ(old_message.rfind(old_start, 0), 0u) << old_message;
  EXPECT_NE(old_message.find("keep the old file"), std::string::npos) << old_message;
  EXPECT_NE(old_message.find("start a new database"), std::string::npos) << old_message;

  TempDb newer("newer");
  plant_schema(newer.path(), history_schema + 1);
  const std::string new_message = open_error(newer.path());
  EXPECT_NE(new_message.find("written by schema " + std::to_string(history_schema + 1)),
            std::string::npos)
      << new_message;
  EXPECT_NE(new_message.find("newer demcheck"), std::string::npos) << new_message;
}

TEST(HistoryOpen, MissingFolderAndFolderPathAreClearErrors) {
  const fs::path folder =
      fs::temp_directory_path() / ("demcheck_history_no_such_folder_" + std::to_string(getpid()));
  const std::string path = (folder / "history.sqlite").string();
  EXPECT_EQ(open_error(path), path + ": cannot open or create the history database: folder " +
                                  folder.string() + " does not exist");
  EXPECT_FALSE(fs::exists(folder));
  const std::string temp = fs::temp_directory_path().string();
  EXPECT_EQ(open_error(temp), temp + ": is a folder, not a database file");
}

// Runs `body` in a child process that exits 0 when it returns and 1 when it throws; never returns.
template <class Body>
[[noreturn]] void run_child(Body body) {
  int code = 0;
  try {
    body();
  } catch (const std::exception& e) {
    fprintf(stderr, "history_test child %d: %s\n", getpid(), e.what());
    code = 1;
  }
  _exit(code);  // no atexit handlers, no gtest teardown in the child
}

// Each run's host names how many rows it must have: a partial run shows up as a mismatch.
void expect_only_complete_runs(const std::string& path, size_t earlier_runs) {
  HistoryDb db(path);
  EXPECT_EQ(db.integrity_check(), "ok");
  std::vector<RunSummary> runs = db.list_runs();
  ASSERT_GE(runs.size(), earlier_runs);
  for (const RunSummary& run : runs) {
    const size_t expected = std::stoul(run.info.host.substr(run.info.host.find('=') + 1));
    EXPECT_EQ(db.rows(run.id).size(), expected) << "run " << run.id << " is partial";
  }
  EXPECT_EQ(raw_query(path, "SELECT COUNT(*) FROM rows WHERE run_id NOT IN (SELECT id FROM runs)"),
            "0");
}

TEST(HistoryCrash, KilledWriterLeavesOnlyCompleteRuns) {
  TempDb temp("crash");
  {
    HistoryDb db(temp.path());
    db.store_run(make_info("nightly", "rows=3"), many_rows(3, "early"), {});
    db.store_run(make_info("nightly", "rows=5"), many_rows(5, "early"), {});
  }
  const std::vector<Row> big = many_rows(crash_run_rows, "big");
  const RunInfo big_info = make_info("nightly", "rows=" + std::to_string(crash_run_rows));
  int killed = 0;
  size_t runs_so_far = 2;
  for (int delay_ms : {2, 5, 10, 20, 40}) {
    SCOPED_TRACE("killed " + std::to_string(delay_ms) + " ms into store_run");
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      run_child([&] {
        HistoryDb db(temp.path());
        if (write(ready[1], "r", 1) != 1) throw std::runtime_error("cannot signal the parent");
        db.store_run(big_info, big, {});
      });
    }
    close(ready[1]);
    char c;
    ASSERT_EQ(read(ready[0], &c, 1), 1) << "the child did not open the database";
    close(ready[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    if (WIFSIGNALED(status))
      ++killed;
    else
      EXPECT_EQ(WEXITSTATUS(status), 0);
    expect_only_complete_runs(temp.path(), runs_so_far);
    runs_so_far = HistoryDb(temp.path()).list_runs().size();
  }
  EXPECT_GT(killed, 0) << "no child was killed mid-write: the test proved nothing";
  // And the database still takes a run after the crashes.
  HistoryDb db(temp.path());
  long id = db.store_run(make_info("nightly", "rows=4"), many_rows(4, "after"), {});
  EXPECT_EQ(db.rows(id).size(), 4u);
}

TEST(HistoryConcurrency, TwoWritersAtOnceStoreTwoCompleteRuns) {
  TempDb temp("concurrent");  // not created yet: the two writers also race to create the schema
  const std::vector<std::string> hosts = {"child-1", "child-2"};
  std::vector<std::vector<Row>> rows;
  for (const std::string& host : hosts) rows.push_back(many_rows(concurrent_run_rows, host));
  int go[2];
  ASSERT_EQ(pipe(go), 0);
  std::vector<pid_t> children;
  for (size_t i = 0; i < hosts.size(); ++i) {
    pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      run_child([&] {
        close(go[1]);
        char c;
        if (read(go[0], &c, 1) != 0) throw std::runtime_error("unexpected byte on the go pipe");
        HistoryDb db(temp.path());
        db.store_run(
            make_info("nightly", hosts[i] + " rows=" + std::to_string(concurrent_run_rows)),
            rows[i], {});
      });
    }
    children.push_back(child);
  }
  close(go[0]);
  close(go[1]);  // both children read end-of-file at the same moment and start
  for (pid_t child : children) {
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed (see stderr)";
  }
  expect_only_complete_runs(temp.path(), hosts.size());
  HistoryDb db(temp.path());
  std::vector<RunSummary> runs = db.list_runs();
  ASSERT_EQ(runs.size(), 2u);
  std::set<std::string> seen;
  for (const RunSummary& run : runs) {
    const std::string host = run.info.host.substr(0, run.info.host.find(' '));
    seen.insert(host);
    for (const Row& r : db.rows(run.id)) ASSERT_EQ(r.note, host) << "rows of two runs mixed";
  }
  EXPECT_EQ(seen, std::set<std::string>(hosts.begin(), hosts.end()));
}

}  // namespace
}  // namespace demcheck
