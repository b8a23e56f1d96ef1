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

// The columns a test's file must have (checked once per file): the common ones and the test's own.
std::vector<std::string> required_columns(const RecordedTest& test);

// The row's metrics under our names, by its test (recorded_tests.h).
RecordedMetrics map_metrics(const CsvTable& table, const CsvRow& row, const RecordedRun& run);

// One per recorded test that records metrics, named in recorded_tests.cpp.
using MapMetrics = void (*)(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);
void cohesion_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);
void normal_impact_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);
void oblique_impact_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);
void sliding_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);
void rolling_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);
void spinning_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m);

}  // namespace demcheck::chrono
