// What `verify` writes beside the divergence table for the report (docs/report-data.md): the run
// (run.json) and the kept trajectories, thinned for drawing (data/). Nothing here computes physics.
#pragma once

#include <string>
#include <vector>

#include "harness/compare/compare.h"
#include "harness/run/matrix.h"
#include "demcheck/core/results.h"
#include "harness/report/run_info.h"

namespace demcheck {

// A trajectory of the report is thinned to at most this many frames (first and last kept), its
// numbers written with this many significant digits: enough to draw, small enough to keep every
// night's run in the history database (~12 MB for the full matrix).
constexpr std::size_t kReportMaxFrames = 500;
constexpr int kReportDigits = 7;

// The run: start time, git commit and host filled in here; codes and wall times from the matrix.
// `started_at` is the run's start (ISO 8601 UTC, see utc_timestamp).
RunInfo collect_run_info(const std::string& kind, const std::string& started_at, double wall_seconds,
                         const std::vector<std::vector<CodeResults>>& matrix, bool with_recorded);

// "2026-12-13T19:15:19Z" for now.
std::string utc_timestamp();

// The source tree's commit ("<sha>", "<sha>-dirty" with uncommitted changes, "unknown" outside git).
std::string source_commit();

// DIR/run.json: the RunInfo plus counts by code label and status.
void write_run_json(const RunInfo& info, const std::vector<Row>& rows, const std::string& dir);

// DIR/data/index.json and DIR/data/<test>/<code>/<model>_<case>{,_contacts}.csv for every case whose
// trajectory was kept (kinds::keeps_trajectory) by every code that ran it; and DIR/data/plots.json.
void write_report_data(const std::vector<Scenario>& scenarios, const std::vector<std::vector<CodeResults>>& matrix,
                       const std::string& dir);

// DIR/data/plots.json: what reports/plot.py draws for each test, as its kind declares it (the first
// scenario of a test names its kind).
void write_plot_specs(const std::vector<Scenario>& scenarios, const std::string& dir);

}  // namespace demcheck
