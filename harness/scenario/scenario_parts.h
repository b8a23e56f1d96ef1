// Internal to the scenario parser: one reader per part of the file. scenario.cpp calls them in order;
// the formats they accept are documented in docs/scenarios.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/scenario/scenario_reader.h"

namespace demcheck::scenario_detail {

// ---- scenario_sections.cpp: [test], [run], [gravity], [observe], [tolerances], [notes] ----

struct TestSection {
  std::string name;
  TestKind kind;            // registered (harness/kinds/registry.cpp)
  std::string description;
  std::string case_label;  // used when there is no [sweep]
};
TestSection read_test(const Section& root, bool has_sweep);

// [run] into `c`; returns run.models in file order.
std::vector<NormalModel> read_run(const Section& root, Case& c);
void read_gravity(const Section& root, Case& c);
void read_observe(const Section& root, Case& c);

// In file order. `models` are run.models: a tolerance may only name those.
// [tolerances.METRIC] or [cross_tolerances.METRIC] (same keys).
std::vector<Tolerance> read_tolerances(const Section& root, const std::vector<NormalModel>& models,
                                       std::string_view section);
std::vector<ExpectedDivergence> read_expected_divergences(const Section& root);
std::map<std::string, std::string> read_notes(const Section& root);

// ---- scenario_report.cpp: [report] ----

// `case_labels` are the labels of the scenario's cases (a choice may only name those).
ReportChoice read_report(const Section& root, const std::vector<std::string>& case_labels);

// ---- scenario_literature.cpp: [literature.METRIC] ----

// `models` are run.models, `case_labels` the scenario's case labels ("sweep" too when it has a sweep).
std::vector<LiteratureValue> read_literature(const Section& root, const std::vector<NormalModel>& models,
                                             const std::vector<std::string>& case_labels, bool has_sweep);

// ---- scenario_bodies.cpp: [materials.*], [bodies.*] ----

std::map<std::string, Material> read_materials(const Section& root);
// The section's `material` key: the name of one of `materials` (else a message listing them).
std::string read_material_name(const Section& s, const std::map<std::string, Material>& materials);
// In file order; every body's material must be one of `materials`.
std::vector<BodySpec> read_bodies(const Section& root, const std::map<std::string, Material>& materials);

// ---- scenario_cloud.cpp: [cloud], [stop] ----

// Places the cloud (solver/insertion.h) and appends its spheres to c.bodies; needs c.materials.
void read_cloud(const Section& root, Case& c);
// [stop]; required for a settling test. Needs c.duration.
void read_stop(const Section& root, Case& c);

// ---- scenario_sweep.cpp: [sweep] ----

// One step of a sweep target path: a key of a table or an index into an array.
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;
};

// One value of the sweep and the line of the entry (values, linspace, ranges[k]) that produced it.
struct SweepPoint {
  double value = 0.0;
  int line = 0;
};

struct Sweep {
  std::string name;              // "e"
  std::string target;            // "materials.bead.restitution", as written
  std::vector<PathStep> path;    // target, split
  bool target_is_integer = false;  // keep integer keys (record_every) integers when values allow
  int digits = 2;
  std::vector<SweepPoint> points;  // sorted ascending, duplicates dropped
};

// Reads and checks [sweep] against the file's tree (the target must exist and be numeric).
// `nightly` adds the values of sweep.nightly_ranges (which are validated either way).
std::optional<Sweep> read_sweep(const Section& root, bool nightly);
// Replaces the target's value in the tree, so that the section readers validate it like any key.
void write_sweep_value(toml::table& root, const Sweep& sweep, double value);
// "e=0.50": the case label of one sweep value.
std::string sweep_label(const Sweep& sweep, double value);

}  // namespace demcheck::scenario_detail
