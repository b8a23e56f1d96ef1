// The nightly's mutation check: tools/mutation-check plants one physics defect at a time in a copy of
// the solver and runs verify on it; its score becomes rows of the run, so that the history keeps it
// and `demcheck diff` shows a defect that stopped being caught as a new failure.
#include "harness/history/mutation_rows.h"

#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "demcheck/core/subprocess.h"
#include "harness/report/results_io.h"

namespace demcheck {

namespace {

Row mutation_row(const std::string& label, const std::string& metric, double value, double expected,
                 const std::string& note) {
  Row row;
  row.test = "mutation";
  row.case_label = label;
  row.model = "";
  row.code = "solver";
  row.metric = metric;
  row.value = value;
  row.expected = expected;
  row.reference = "mutation-check";
  row.tol = 0.0;
  row.tol_kind = "abs";
  row.note = note;
  grade(row);
  return row;
}

}  // namespace

std::vector<Row> mutation_rows(const std::string& script, const std::vector<std::string>& arguments,
                               const std::string& out_dir, double timeout_seconds) {
  namespace fs = std::filesystem;
  const std::string folder = (fs::path(out_dir) / "mutation").string();
  fs::create_directories(folder);
  std::vector<std::string> argv{script, "--out", folder};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const std::string log = (fs::path(folder) / "mutation-check.log").string();
  const ProcessResult r = run_process(argv, fs::current_path().string(), log, timeout_seconds);
  const std::string summary = (fs::path(folder) / "mutation.json").string();
  std::ifstream in(summary);
  nlohmann::json j;
  if (in) j = nlohmann::json::parse(in, nullptr, false);
  if (!in || j.is_discarded() || !j.contains("defects")) {
    Row row = mutation_row("score", "caught", std::numeric_limits<double>::quiet_NaN(), 0.0, "");
    row.status = "failed";
    row.note = describe_failure(r, "the mutation check") + "; no readable " + summary;
    return {row};
  }
  std::vector<Row> rows;
  for (const nlohmann::json& d : j["defects"]) {
    const std::string id = d.value("id", std::string("?")) + " " + d.value("name", std::string());
    const std::string status = d.value("status", std::string("?"));
    rows.push_back(mutation_row(id, "caught", status == "caught" ? 1.0 : 0.0, 1.0,
                                d.value("description", std::string()) + " (" + status + ")"));
  }
  const nlohmann::json score = j.value("score", nlohmann::json::object());
  rows.push_back(mutation_row("score", "caught", score.value("caught", 0.0), score.value("total", 0.0),
                              "defects caught of those run; the table is in mutation/mutation.md"));
  return rows;
}

}  // namespace demcheck
