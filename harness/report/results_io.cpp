#include "harness/report/results_io.h"

#include "demcheck/core/file_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace demcheck {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// Statuses in the order the markdown summary lists them.
const std::vector<std::string> known_statuses = {"pass", "fail", "info", "unavailable", "failed"};

bool is_terminal(const std::string& status) {
  return status == "unavailable" || status == "failed";
}

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}

// One row with its keys in the documented order (results.json stays readable).
nlohmann::ordered_json ordered_row(const Row& row) {
  return nlohmann::ordered_json{
      {"test", row.test},           {"case", row.case_label},       {"model", row.model},
      {"code", row.code},           {"metric", row.metric},         {"value", number(row.value)},
      {"expected", number(row.expected)}, {"reference", row.reference},
      {"abs_err", number(row.abs_err)},   {"rel_err", number(row.rel_err)},
      {"tol", number(row.tol)},     {"tol_kind", row.tol_kind},     {"status", row.status},
      {"note", row.note},           {"variant", row.variant}};
}

double number_from(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) return nan;
  return it->get<double>();
}

std::string string_from(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) return "";
  return it->get<std::string>();
}

// 6 significant digits; non-finite as "n/a".
std::string cell(double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : "n/a"; }

// A markdown table cell: no pipes or line breaks inside.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n' || ch == '\r') out += ' ';
    else out += ch;
  }
  return out;
}

std::string tol_cell(const Row& row) {
  if (!std::isfinite(row.tol)) return "n/a";
  return row.tol_kind.empty() ? cell(row.tol) : cell(row.tol) + " " + row.tol_kind;
}

std::vector<std::string> tests_in_order(const std::vector<Row>& rows) {
  std::vector<std::string> tests;
  for (const Row& r : rows)
    if (std::find(tests.begin(), tests.end(), r.test) == tests.end()) tests.push_back(r.test);
  return tests;
}

void write_summary(std::ostringstream& md, const std::vector<Row>& rows,
                   const std::vector<std::string>& tests) {
  std::map<std::string, std::map<std::string, int>> counts;  // test -> status -> count
  std::map<std::string, int> totals;
  for (const Row& r : rows) {
    const bool known =
        std::find(known_statuses.begin(), known_statuses.end(), r.status) != known_statuses.end();
    const std::string status = known ? r.status : "other";
    ++counts[r.test][status];
    ++totals[status];
  }
  std::vector<std::string> columns = known_statuses;
  if (totals.count("other")) columns.push_back("other");
  md << "## Summary\n\n| test |";
  for (const auto& s : columns) md << " " << s << " |";
  md << " total |\n|---|";
  for (std::size_t k = 0; k <= columns.size(); ++k) md << "---|";
  md << "\n";
  auto line = [&](const std::string& name, std::map<std::string, int>& by_status) {
    int total = 0;
    md << "| " << cell(name) << " |";
    for (const auto& s : columns) {
      md << " " << by_status[s] << " |";
      total += by_status[s];
    }
    md << " " << total << " |\n";
  };
  for (const auto& t : tests) line(t, counts[t]);
  line("**all**", totals);
  md << "\n";
}

}  // namespace

void grade(Row& row) {
  if (is_terminal(row.status)) return;
  row.abs_err = row.value - row.expected;
  if (row.expected != 0.0) {
    row.rel_err = row.abs_err / std::abs(row.expected);
  } else {
    // Relative error against 0 is undefined unless the value is 0 too.
    row.rel_err = row.abs_err == 0.0 ? 0.0 : nan;
  }
  if (std::isnan(row.tol)) {
    row.status = "info";
    return;
  }
  double err = nan;
  if (row.tol_kind == "abs") err = row.abs_err;
  else if (row.tol_kind == "rel") err = row.rel_err;
  else throw std::invalid_argument("grade: tol_kind '" + row.tol_kind + "' is neither abs nor rel");
  // NaN compares false: a NaN value or expected fails.
  row.status = std::abs(err) <= row.tol ? "pass" : "fail";
}

nlohmann::json to_json(const Row& row) { return nlohmann::json(ordered_row(row)); }

Row row_from_json(const nlohmann::json& j) {
  Row row;
  row.test = string_from(j, "test");
  row.case_label = string_from(j, "case");
  row.model = string_from(j, "model");
  row.code = string_from(j, "code");
  row.metric = string_from(j, "metric");
  row.value = number_from(j, "value");
  row.expected = number_from(j, "expected");
  row.reference = string_from(j, "reference");
  row.abs_err = number_from(j, "abs_err");
  row.rel_err = number_from(j, "rel_err");
  row.tol = number_from(j, "tol");
  row.tol_kind = string_from(j, "tol_kind");
  row.status = string_from(j, "status");
  row.note = string_from(j, "note");
  row.variant = string_from(j, "variant");
  return row;
}

void write_results_json(const std::vector<Row>& rows, const std::string& path) {
  nlohmann::ordered_json array = nlohmann::ordered_json::array();
  for (const Row& r : rows) array.push_back(ordered_row(r));
  // nlohmann writes doubles with max_digits10 significant digits: they read back bit-identical.
  write_file_atomically(path, array.dump(2) + "\n");
}

std::vector<Row> read_results_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json array = nlohmann::json::parse(in);
  if (!array.is_array()) throw std::runtime_error(path + ": results.json must be a JSON array");
  std::vector<Row> rows;
  rows.reserve(array.size());
  for (const auto& j : array) rows.push_back(row_from_json(j));
  return rows;
}

void write_results_md(const std::vector<Row>& rows, const std::string& path,
                      const std::string& header_text) {
  std::ostringstream md;
  if (!header_text.empty()) md << header_text << (header_text.back() == '\n' ? "\n" : "\n\n");
  const std::vector<std::string> tests = tests_in_order(rows);
  write_summary(md, rows, tests);
  for (const auto& t : tests) {
    md << "## " << cell(t) << "\n\n"
       << "| case | model | code | metric | value | expected | abs_err | rel_err | tol | status | note |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows) {
      if (r.test != t) continue;
      md << "| " << cell(r.case_label) << " | " << cell(r.model) << " | "
         << cell(code_label(r.code, r.variant)) << " | "
         << cell(r.metric) << " | " << cell(r.value) << " | " << cell(r.expected) << " | "
         << cell(r.abs_err) << " | " << cell(r.rel_err) << " | " << tol_cell(r) << " | "
         << cell(r.status) << " | " << cell(r.note) << " |\n";
    }
    md << "\n";
  }
  write_file_atomically(path, md.str());
}

}  // namespace demcheck
