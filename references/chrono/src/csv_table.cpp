#include "csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace demcheck::chrono {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cellText;
  std::istringstream in(line);
  while (std::getline(in, cellText, ',')) cells.push_back(cellText);
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // a trailing empty cell
  return cells;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

[[noreturn]] void fail_at(const CsvTable& table, int line, const std::string& what) {
  throw std::runtime_error(table.path + ":" + std::to_string(line) + ": " + what);
}

CsvTable read_csv(const std::string& path) {
  CsvTable table;
  table.path = path;
  table.file_name = std::filesystem::path(path).filename().string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the recorded file");
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    text = trim(text);
    if (text.empty()) continue;
    std::vector<std::string> cells = split(text);
    for (std::string& c : cells) c = trim(c);
    if (table.header.empty()) {
      table.header = cells;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (cells[k].empty()) fail_at(table, line, "empty column name in the header (column " + std::to_string(k + 1) + ")");
        if (!table.column.emplace(cells[k], k).second) fail_at(table, line, "column \"" + cells[k] + "\" appears twice");
      }
      continue;
    }
    if (cells.size() != table.header.size())
      fail_at(table, line, "expected " + std::to_string(table.header.size()) + " cells as in the header, got " +
                               std::to_string(cells.size()));
    table.rows.push_back({line, std::move(cells)});
  }
  if (table.header.empty()) fail_at(table, 1, "empty file: no header line");
  return table;
}

void require_columns(const CsvTable& table, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    if (!table.column.count(name)) fail_at(table, 1, "missing column \"" + name + "\" in the header");
}

const std::string& cell(const CsvTable& table, const CsvRow& row, const std::string& name) {
  const auto it = table.column.find(name);
  if (it == table.column.end()) fail_at(table, 1, "missing column \"" + name + "\" in the header");
  return row.cells[it->second];
}

double number(const CsvTable& table, const CsvRow& row, const std::string& name) {
  const std::string& text = cell(table, row, name);
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    fail_at(table, row.line, "column " + name + ": expected a finite number, got \"" + text + "\"");
  return value;
}

}  // namespace demcheck::chrono
