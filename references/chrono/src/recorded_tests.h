// Chrono's recorded tests, one row each, in its files' own numbering (t1 .. t7, data/README.md): the
// kind of our scenarios each was run as, by the kind's registered name, the columns of its files, and
// how a row gives the run's settings and our metrics. This table is Chrono's whole mapping of the
// test kinds; a kind without a row here has no recorded file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "metrics.h"
#include "recorded_run.h"

namespace demcheck::chrono {

struct RecordedTest {
  std::string_view id;                // the first column of its files: "t3"
  std::string_view kind;              // our test kind: the recorded rows are matched to its cases
  std::vector<std::string> columns{}; // its own columns, beside backend, model, mode, e_in
  ReadSettings settings = nullptr;    // nullptr: nothing beyond the common columns
  MapMetrics metrics = nullptr;       // nullptr: it records no metric
  // Our label for a recorded run no case of ours matches: a format of the sweep value ("e={:.3f}")
  // where the test sweeps, else the label itself (used only when our scenarios have no such case).
  std::string_view label;
  bool file_qualifier = true;         // the file name qualifies the variant ("t4_mc_e0.9.csv" -> "e0.9")
  bool tangential_memory = false;     // the tangential force acts: MultiStep must differ from OneStep
};

// The test whose files start with `id`; nullptr for anything else.
const RecordedTest* recorded_test(std::string_view id);

}  // namespace demcheck::chrono
