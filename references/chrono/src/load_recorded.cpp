// Every recorded CSV file -> RecordedCase values matched to our scenario's cases. Checks that span
// rows (a model or mode whose row repeats another's cell for cell) are made per file, after reading.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "csv_table.h"
#include "demcheck/chrono/chrono.h"
#include "metrics.h"
#include "demcheck/core/given.h"
#include "recorded_run.h"
#include "recorded_tests.h"

namespace demcheck::chrono {

namespace {

// Two sweep values are one case within this (the scenario parser drops values closer than 1e-9).
constexpr double kSameSweepValue = 1e-9;

// Our cases of the kind a recorded test was run as: the one place a kind is named here.
std::vector<const Case*> cases_of(const std::vector<Scenario>& scenarios, const RecordedTest& test) {
  std::vector<const Case*> found;
  for (const Scenario& s : scenarios)
    for (const Case& c : s.cases)
      if (c.kind.name == test.kind) found.push_back(&c);
  return found;
}

// The first case of the run's model and sweep value whose scenario parameters match the run's
// (`matches`), else the first of that model and sweep value (its mismatches are then reported).
const Case* matching_case(const std::vector<const Case*>& cases, const RecordedRun& run,
                          const std::function<bool(const Case&)>& matches) {
  const Case* first = nullptr;
  for (const Case* c : cases) {
    if (c->model != run.model) continue;
    const bool same_value = !run.sweep_value
                                ? c->sweep_name.empty()
                                : !c->sweep_name.empty() && std::abs(c->sweep_value - *run.sweep_value) <= kSameSweepValue;
    if (!same_value) continue;
    if (matches(*c)) return c;
    if (first == nullptr) first = c;
  }
  return first;
}

// Our label for a value no case of ours has: "{sweep name}={value}" with the decimals of the
// scenario's own labels ("phi=10.0"), or the test's single case label. Only when the scenarios have
// no case of this test at all does it fall back on the names of the bundled scenario files.
std::string label_without_case(const std::vector<const Case*>& cases, const RecordedRun& run) {
  for (const Case* c : cases) {
    if (run.sweep_value && !c->sweep_name.empty()) {
      const std::size_t point = c->label.find('.');
      const int digits = point == std::string::npos ? 0 : static_cast<int>(c->label.size() - point - 1);
      return fmt::format("{}={:.{}f}", c->sweep_name, *run.sweep_value, digits);
    }
    if (!run.sweep_value && c->sweep_name.empty()) return c->label;
  }
  const std::string_view label = run.test->label;
  return run.sweep_value ? fmt::format(fmt::runtime(label), *run.sweep_value) : std::string(label);
}

// The row's cells without the given column: equal keys mean "the same run but for that column".
std::string cells_without(const CsvRow& row, std::size_t skipped) {
  std::string key;
  for (std::size_t k = 0; k < row.cells.size(); ++k)
    if (k != skipped) key += row.cells[k] + ",";
  return key;
}

// A recorded row that repeats, cell for cell, another row of the same file that differs only in the
// normal model (t3_seq and t4_seq: Flores = Hooke) cannot be told apart from it: say so loudly rather
// than present it as that model's result.
void flag_repeated_models(const CsvTable& table, std::vector<RecordedCase>& out, std::size_t first) {
  const std::size_t model_column = table.column.at("model");
  std::map<std::string, std::size_t> seen;  // key -> row index
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto [it, fresh] = seen.emplace(cells_without(table.rows[r], model_column), r);
    if (fresh) continue;
    RecordedCase& rc = out[first + r];
    const CsvRow& earlier = table.rows[it->second];
    const std::string other = cell(table, earlier, "model");
    rc.parameter_mismatches.insert(
        rc.parameter_mismatches.begin(),
        fmt::format("model: this {} row repeats the {} row of line {} cell for cell: the recorded run cannot be "
                    "told apart from {}, so these are not {} values", rc.model, other, earlier.line, other, rc.model));
    for (auto& [metric, value] : rc.values)
      rc.notes[metric] += (rc.notes[metric].empty() ? "" : "; ") +
                          fmt::format("identical to the recorded {} row (line {}): not a {} result", other, earlier.line, rc.model);
  }
}

// In the tests where the tangential force acts (4, 5, 6), MultiStep must differ from OneStep, which
// keeps no memory. A MultiStep row that repeats its OneStep row (t4_seq) shows no memory either.
void flag_repeated_modes(const CsvTable& table, const RecordedTest& test, std::vector<RecordedCase>& out,
                         std::size_t first) {
  if (!test.tangential_memory) return;
  const std::size_t mode_column = table.column.at("mode");
  std::map<std::string, std::size_t> seen;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto [it, fresh] = seen.emplace(cells_without(table.rows[r], mode_column), r);
    if (fresh) continue;
    RecordedCase& rc = out[first + r];
    const int line = table.rows[it->second].line;
    for (auto& [metric, value] : rc.values)
      rc.notes[metric] += (rc.notes[metric].empty() ? "" : "; ") +
                          fmt::format("identical to the OneStep row (line {}): this MultiStep run shows no tangential "
                                      "memory either", line);
  }
}

// The recorded coefficients of the run, for the contact of the moving body with the plate of our
// case (Chrono's material composition is the minimum, physics.md eq. (11), as ours: the recorded
// values are the pair's). Chrono's stiffness and dashpots are its own, from E, nu and e: not recorded.
std::vector<GivenParameter> recorded_given(const RecordedSettings& r, const Case& c) {
  std::vector<GivenParameter> given;
  if (!r.plate) return given;
  for (const ContactType& type : contact_types(c)) {
    if (c.bodies[type.j].shape != Shape::plate) continue;
    auto add = [&](const std::string& name, const std::string& keyword, double value) {
      if (!std::isnan(value)) given.push_back({type.name, name, keyword, value, "-", value, given_definition(name, c.model)});
    };
    // Chrono's dashpots take ln(max(e, eps)) (physics.md eq. (23)): e = 0 is e = eps
    add("e_n", "ChContactMaterialSMC restitution (recorded)", r.restitution);
    if (!given.empty() && given.back().name == "e_n")
      given.back().normalised = std::max(given.back().normalised, std::numeric_limits<double>::epsilon());
    add("mu_s", "ChContactMaterialSMC sliding friction (recorded)", r.friction);
    if (r.rolling_friction > 0.0) add("mu_r", "ChContactMaterialSMC rolling friction (recorded)", r.rolling_friction);
    if (r.spinning_friction > 0.0) add("mu_t", "ChContactMaterialSMC spinning friction (recorded)", r.spinning_friction);
    break;
  }
  return given;
}

void read_file(const std::string& path, const std::vector<Scenario>& scenarios, std::vector<RecordedCase>& out) {
  const CsvTable table = read_csv(path);
  const std::string& id = table.header.front();
  const RecordedTest* test = recorded_test(id);
  if (test == nullptr) fail_at(table, 1, "the first column must name the test (t1 .. t7), got \"" + id + "\"");
  require_columns(table, required_columns(*test));
  const std::vector<const Case*> cases = cases_of(scenarios, *test);
  const std::size_t first = out.size();
  for (const CsvRow& row : table.rows) {
    if (row.cells.front() != id)
      fail_at(table, row.line, "first cell \"" + row.cells.front() + "\", expected \"" + id + "\" as in the header");
    const RecordedRun run = read_run(table, row, *test);
    RecordedMetrics metrics = map_metrics(table, row, run);
    RecordedCase rc;
    rc.model = to_string(run.model);
    rc.variant = run.variant;
    rc.source = run.source;
    rc.values = std::move(metrics.values);
    rc.notes = std::move(metrics.notes);
    const Case* c = matching_case(cases, run, [&](const Case& candidate) {
      bool defining = false;
      compare_parameters(run.settings, candidate, defining);
      return !defining;
    });
    rc.test = c != nullptr ? c->test : !cases.empty() ? cases.front()->test : std::string(test->kind);
    rc.case_label = c != nullptr ? c->label : label_without_case(cases, run);
    if (c == nullptr) {
      rc.parameter_mismatches.push_back(fmt::format("no matching case of ours: no {} case {} for model {}", rc.test,
                                                    rc.case_label, rc.model));
    } else {
      rc.given = recorded_given(run.settings, *c);
      bool defining = false;
      rc.parameter_mismatches = compare_parameters(run.settings, *c, defining);
      rc.matched = !defining;
      if (defining)
        rc.parameter_mismatches.insert(rc.parameter_mismatches.begin(),
                                       fmt::format("no matching case of ours: the nearest, {} {} ({}), differs in the "
                                                   "scenario parameters below", c->test, c->label, rc.model));
    }
    out.push_back(std::move(rc));
  }
  flag_repeated_models(table, out, first);
  flag_repeated_modes(table, *test, out, first);
}

}  // namespace

std::vector<RecordedCase> load_recorded(const std::string& data_dir, const std::vector<Scenario>& scenarios) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(data_dir, error)) throw std::runtime_error(data_dir + ": not a directory of recorded files");
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(data_dir))
    if (entry.is_regular_file() && entry.path().extension() == ".csv") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  std::vector<RecordedCase> out;
  for (const std::string& path : files) read_file(path, scenarios, out);
  return out;
}

}  // namespace demcheck::chrono
