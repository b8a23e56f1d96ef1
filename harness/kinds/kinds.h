// The test kinds. A kind is one folder, harness/kinds/<name>/, that says what a test of that kind
// observes, predicts, keeps and draws, and one line of harness/kinds/registry.cpp. Nothing outside
// those folders branches on a kind: the stages ask the registry.
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "demcheck/core/case.h"
#include "demcheck/core/trajectory.h"
#include "harness/observe/observables.h"

namespace demcheck::kinds {

// A closed-form expected value of one metric (the reference "analytic" of the rows).
struct Expectation {
  double value;      // NaN: reported, not asserted (see note)
  std::string note;  // the equation cited, or why not asserted
};
using Expectations = std::map<std::string, Expectation>;

using ObserveCase = void (*)(const Case& c, const Trajectory& t, Observables& out);
using ObserveSweep = Observables (*)(const std::vector<const Case*>& cases,
                                     const std::vector<const Observables*>& per_case);
using PredictCase = Expectations (*)(const Case& c);
using PredictSweep = Expectations (*)(const std::vector<Case>& cases_of_one_model);
using Pictures = nlohmann::json (*)(const std::string& test);

// The physical dimension of a metric, for the scale a vanishing value is measured against (the
// absolute floor of the invariance rows, harness/compare/invariance.h).
enum class Dimension { unknown, ratio, length, speed, spin, time, force, torque, angle_deg };
using MetricDimension = Dimension (*)(std::string_view metric);
using DimensionTable = std::initializer_list<std::pair<std::string_view, Dimension>>;

// `metric` looked up in a kind's table of its metrics; unknown when absent.
inline Dimension look_up(DimensionTable table, std::string_view metric) {
  for (const auto& [name, dimension] : table)
    if (name == metric) return dimension;
  return Dimension::unknown;
}

// One registered kind: plain data and the functions of its folder.
struct Kind {
  std::string name{};            // the word of [test] kind, and "kind:<name>" in a code's allow-list
  ObserveCase observe = nullptr;           // metrics of one case, from a trajectory of >= 2 frames
  ObserveSweep observe_sweep = nullptr;    // metrics over one model's sweep; nullptr: none
  PredictCase predict = nullptr;           // closed forms of one case; a metric without one is absent
  PredictSweep predict_sweep = nullptr;    // closed forms of the sweep metrics; nullptr: none
  CaseChoice keep_trajectories{};          // [report] defaults (docs/scenarios.md)
  CaseChoice compare_trajectories{};
  bool container = false;                  // Case::container of its cases
  bool needs_stop = false;                 // its scenarios must have a [stop] table
  Pictures pictures = nullptr;             // its pictures as data for reports/plot.py (docs/report-data.md)
  MetricDimension dimension = nullptr;     // the dimension of each of its metrics; nullptr: unknown
};

// Every registered kind, in the order of harness/kinds/registry.cpp.
const std::vector<Kind>& registered();
// The registered names, in that order (the parser's "expected one of ...").
std::vector<std::string_view> names();
// The kind registered under `name`; nullptr when there is none.
const Kind* find(std::string_view name);

// The closed forms of a case's kind; empty for an unregistered kind. May throw
// std::invalid_argument when a body the kind needs is missing.
Expectations predict(const Case& c);
// The closed forms of one model's sweep (the cases' kind is that of the first).
Expectations predict_sweep(const std::vector<Case>& cases_of_one_model);

// The dimension of `metric` of the case's kind (per-case and sweep metrics alike); unknown for an
// unregistered kind, a kind that declares none, or a metric it does not know.
Dimension dimension_of(const Case& c, std::string_view metric);

// Whether the report compares the trajectories of case `c` of `s` between codes, and whether it
// keeps them at all (for its pictures; a compared trajectory is kept): [report] of the scenario
// where it says, else the default of its kind. The others are dropped once observed.
bool compares_trajectory(const Scenario& s, const Case& c);
bool keeps_trajectory(const Scenario& s, const Case& c);

}  // namespace demcheck::kinds
