// A recorded CSV file: a header line naming the columns, then one row per run. Every cell is
// addressed by column name; a malformed file is reported as "FILE:LINE: what".
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace demcheck::chrono {

struct CsvRow {
  int line = 0;                    // 1-based line in the file
  std::vector<std::string> cells;
};

struct CsvTable {
  std::string path;                // as given, for messages
  std::string file_name;           // "t3_mc.csv"
  std::vector<std::string> header;
  std::map<std::string, std::size_t> column;  // name -> index
  std::vector<CsvRow> rows;
};

// Reads the whole file: header, rows with as many cells as the header, blank lines skipped.
CsvTable read_csv(const std::string& path);

// "FILE:LINE: what", the error of everything below.
[[noreturn]] void fail_at(const CsvTable& table, int line, const std::string& what);

// The cell of `name` (the header must have it: else an error at line 1).
const std::string& cell(const CsvTable& table, const CsvRow& row, const std::string& name);

// The cell as a finite number (the whole cell must parse), else an error naming the column.
double number(const CsvTable& table, const CsvRow& row, const std::string& name);

// Checks that the header names every column in `names` (error at line 1 otherwise).
void require_columns(const CsvTable& table, const std::vector<std::string>& names);

}  // namespace demcheck::chrono
