// A recorded run of a code that cannot run here (its output kept as data, e.g. Chrono's), keyed like
// our own observables and matched to one of our cases.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcheck/core/given.h"

namespace demcheck {

struct RecordedCase {
  std::string test;          // our scenario's Case::test, e.g. "normal_impact"
  std::string case_label;    // our label for that case, e.g. "e=0.500", "phi=65.0", "g=9.9", "box v0=5"
  std::string model;         // "hooke" | "hertz" | "flores"
  std::string variant;       // "mc/OneStep", "seq/OneStep", "mc/MultiStep/plate 100 m", ...
  std::map<std::string, double> values;        // our metric names -> recorded value (NaN: did not stop)
  std::map<std::string, std::string> notes;    // metric -> explanation (a documented defect, a conversion)
  std::vector<std::string> parameter_mismatches;  // where the recorded run differs from our Case
  std::string source;        // "t3_mc.csv:12": the file and line the values came from
  // What the recorded run was given, from its recorded settings (given.h), for the contact of our
  // nearest case; empty without one.
  std::vector<GivenParameter> given;
  // The recorded run is the case `case_label` of ours: no parameter that defines the scenario
  // differs (a mode of the recorded code, named by `variant`, may). Only then is it graded against
  // that case's closed form and compared with the solver; otherwise its values are reported.
  bool matched = false;
};

}  // namespace demcheck
