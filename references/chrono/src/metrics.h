// Recorded columns -> our metric names (the observables every code reports, docs/report-data.md), with the
// documented Chrono defects written as notes on the metrics they affect. The mapping table is in
// data/MAPPING.md.
#pragma once

#include <map>
#include <string>

#include "csv_table.h"
#include "recorded_run.h"

namespace demcheck::chrono {

struct RecordedMetrics {
  std::map<std::string, double> values;       // NaN: the recorded run did not stop (-1)
  std::map<std::string, std::string> notes;
};

// The columns each test's file must have (checked once per file).
std::vector<std::string> required_columns(TestKind kind);

RecordedMetrics map_metrics(const CsvTable& table, const CsvRow& row, const RecordedRun& run);

}  // namespace demcheck::chrono
