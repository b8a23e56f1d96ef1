// Scenario files -> Scenario: parse the TOML, validate every part, expand models x sweep values.
#include "harness/scenario/scenario.h"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "harness/kinds/kinds.h"
#include "demcheck/parameterisation/parameterisation.h"
#include "harness/scenario/scenario_parts.h"

namespace demcheck {

namespace {

using namespace scenario_detail;

constexpr std::array<std::string_view, 15> kTopLevelKeys{
    "test",  "run",        "gravity",          "materials",            "bodies", "cloud",  "stop",      "observe",
    "sweep", "tolerances", "cross_tolerances", "expected_divergences", "notes",  "report", "literature"};

toml::table parse_toml(std::string_view text, const Reader& reader) {
  try {
    return toml::parse(text, std::string_view(reader.file()));
  } catch (const toml::parse_error& e) {
    reader.fail(static_cast<int>(e.source().begin.line), "TOML syntax error", e.description());
  }
}

// rest_on (docs/scenarios.md): the sphere's centre moved to where it rests on its partner at the case's
// model's static overlap under its weight and the pair's cohesion, F = m g + F_c (physics.md eq. (64a)):
// along the plate's normal, its position in the plane kept; on a fixed sphere, straight above it
// against gravity.
void place_resting_bodies(Case& c) {
  for (BodySpec& b : c.bodies) {
    if (b.rest_on.empty()) continue;
    const BodySpec& partner = *std::find_if(c.bodies.begin(), c.bodies.end(), [&](const BodySpec& p) { return p.name == b.rest_on; });
    const parameterisation::Pair p = parameterisation::pair_of(c, b, partner);
    const double load = b.mass * c.gravity.norm() + p.cohesion_force;
    const double overlap = parameterisation::static_overlap(
        c.model, load, {p.effective_young, p.effective_radius, p.effective_mass, c.characteristic_velocity});
    if (partner.shape == Shape::plate) {
      const Vec3 n = partner.normal.normalized();
      b.position += (b.radius - overlap - (b.position - partner.position).dot(n)) * n;
    } else {
      b.position = partner.position - (b.radius + partner.radius - overlap) * c.gravity.normalized();
    }
  }
}

// Everything of one case but its model and label: [run], [gravity], [materials], [bodies], [cloud],
// [stop], [observe]; and what its kind declares of its cases.
Case read_case(const Section& root, const TestSection& test, std::vector<NormalModel>& models) {
  Case c;
  c.source_file = root.reader().file();
  c.test = test.name;
  c.kind = test.kind;
  c.container = kinds::find(test.kind.name)->container;  // read_test accepts registered kinds only
  models = read_run(root, c);
  read_gravity(root, c);
  c.materials = read_materials(root);
  c.bodies = read_bodies(root, c.materials);
  for (const BodySpec& b : c.bodies) {
    if (b.rest_on.empty()) continue;
    const BodySpec& partner = *std::find_if(c.bodies.begin(), c.bodies.end(), [&](const BodySpec& p) { return p.name == b.rest_on; });
    const bool pressed = partner.shape == Shape::plate ? c.gravity.dot(partner.normal) < 0.0 : !c.gravity.isZero(0.0);
    if (!pressed || c.gravity_start > 0.0)
      root.section("bodies").section(b.name).fail(
          "rest_on", "expected gravity from the start that presses the body onto its partner (its weight sets the static overlap)");
  }
  read_cloud(root, c);
  read_stop(root, c);
  read_observe(root, c);
  return c;
}

}  // namespace

Scenario parse_scenario(std::string_view toml_text, const std::string& source_name, const ScenarioOptions& options) {
  Reader reader(source_name);
  toml::table tree = parse_toml(toml_text, reader);
  const Section root(reader, tree, "");
  root.allow_only(kTopLevelKeys);

  const TestSection test = read_test(root, root.has("sweep"));
  const std::optional<Sweep> sweep = read_sweep(root, options.nightly);
  std::vector<NormalModel> models;

  // One case template per sweep value. Each value is written into the tree first, so that it is
  // validated (and reported) exactly like the key it replaces.
  std::vector<Case> per_value;
  if (!sweep) {
    per_value.push_back(read_case(root, test, models));
    per_value.back().label = test.case_label;
  } else {
    for (const SweepPoint& point : sweep->points) {
      write_sweep_value(tree, *sweep, point.value);
      reader.set_swept(sweep->target, point.line,
                       fmt::format(" (value from [sweep] {})", sweep->name));
      Case c = read_case(root, test, models);
      c.label = sweep_label(*sweep, point.value);
      c.sweep_name = sweep->name;
      c.sweep_value = point.value;
      per_value.push_back(std::move(c));
    }
    reader.set_swept("", 0, "");
  }

  Scenario scenario;
  scenario.source_file = source_name;
  scenario.test = test.name;
  scenario.kind = test.kind;
  scenario.description = test.description;
  scenario.tolerances = read_tolerances(root, models, "tolerances");
  scenario.cross_tolerances = read_tolerances(root, models, "cross_tolerances");
  scenario.expected_divergences = read_expected_divergences(root);
  scenario.notes = read_notes(root);
  std::vector<std::string> labels;
  for (const Case& c : per_value) labels.push_back(c.label);
  scenario.report = read_report(root, labels);
  scenario.literature = read_literature(root, models, labels, sweep.has_value());
  // Model-major: all sweep values of the first model, then of the next.
  for (NormalModel model : models) {
    for (const Case& base : per_value) {
      scenario.cases.push_back(base);
      scenario.cases.back().model = model;
      place_resting_bodies(scenario.cases.back());
    }
  }
  return scenario;
}

Scenario load_scenario(const std::string& path, const ScenarioOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw ScenarioError(fmt::format("{}: cannot read the scenario file: {}", path, std::strerror(errno)));
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parse_scenario(text.str(), path, options);
}

}  // namespace demcheck
