// The report folder's human-facing files (docs/report-data.md): the pictures drawn by
// reports/plot.py, junit.xml for CI, and index.html, which opens from disk (no server, no network).
// No physics here: every number shown comes from the rows, RunInfo or the plot manifest.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "demcheck/core/results.h"
#include "harness/report/run_info.h"

namespace demcheck {

// What became of the pictures. `reason` says why they are missing (empty when drawn); the pictures
// plot.py could not draw individually are listed in DIR/plots/manifest.json, not here.
struct PlotOutcome {
  bool drawn = false;
  std::string reason;
  double seconds = 0.0;  // wall time of plot.py
};

// Runs `PYTHON SCRIPT DIR` (PYTHON: $DEMCHECK_PYTHON, else /usr/bin/python3; SCRIPT: when empty,
// reports/plot.py of the data folder, data_dir.h) in DIR with a timeout, its output to
// DIR/work/plot.log. Old DIR/plots/*.png and manifest.json are removed first, so what is left
// always belongs to this run. Never throws: a missing python, matplotlib or data folder, a crash
// or a timeout gives drawn = false and the reason (with the first lines of the log).
PlotOutcome draw_plots(const std::string& dir, const std::string& script = "",
                       double timeout_seconds = 300.0);

// junit.xml: one <testsuite> per test (first-appearance order), one <testcase> per row, named
// classname "demcheck.<test>.<code label>.<model>", name "<case> <metric> vs <reference>".
// fail -> <failure>, failed -> <error>, unavailable -> <skipped>; pass, info and
// expected_divergence pass (the divergence's reason in <system-out>). Written atomically.
void write_junit_xml(const std::vector<Row>& rows, const RunInfo& info, const std::string& path);

// DIR/index.html: the run (versions, wall times, counts by status per code), then one section per
// test with its pictures (from DIR/plots/manifest.json, when present) and its rows. Every row is
// one <tr class="s-STATUS"> exactly once; info rows sit in a collapsed <details> per test. Says
// so, and why, when pictures are missing. Written atomically.
void write_index_html(const std::vector<Row>& rows, const RunInfo& info, const PlotOutcome& plots,
                      const std::string& dir);

// The whole report of a finished run into DIR: draw_plots, then DIR/junit.xml and DIR/index.html.
// Returns the plot outcome (also shown in the page). Throws only when a file cannot be written.
PlotOutcome write_report(const std::vector<Row>& rows, const RunInfo& info, const std::string& dir,
                         const std::string& script = "", double plot_timeout_seconds = 300.0);

// Text made safe for HTML and XML, in element content and in quoted attributes: & < > " ' become
// entities; control characters XML 1.0 forbids and bytes that are not valid UTF-8 become U+FFFD.
std::string escape_markup(std::string_view text);

// A number as the report shows it: 6 significant digits; "" for NaN.
std::string format_number(double value);

}  // namespace demcheck
