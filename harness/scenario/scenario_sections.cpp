// [test], [run], [gravity], [observe], [tolerances], [notes] of a scenario file.
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "demcheck/core/results.h"
#include "harness/kinds/kinds.h"
#include "harness/run/code_registry.h"
#include "harness/scenario/scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

constexpr std::array<std::string_view, 4> kTestKeys{"name", "kind", "description", "case"};
constexpr std::array<std::string_view, 12> kRunKeys{
    "models",       "tangential",          "coulomb_reset",     "no_tension", "characteristic_velocity",
    "coulomb_load", "flores_impact_speed", "flores_rest_speed", "dt",         "duration",
    "settle_time",  "record_every"};
constexpr std::array<std::string_view, 3> kGravityKeys{"magnitude", "direction", "start_time"};
constexpr std::array<std::string_view, 8> kObserveKeys{
    "stop_speed", "stop_spin", "window_start", "roll_tolerance", "saturation_tolerance",
    "stop_speed_relative", "stop_spin_relative", "roll_tolerance_relative"};
// A relative threshold is a fraction of the launch: below 1, or the body would count as stopped at once.
constexpr Bound kFraction{0.0, 1.0, true, true};
constexpr std::array<std::string_view, 6> kToleranceKeys{"metric", "kind", "value", "models", "codes", "why"};
constexpr std::array<std::string_view, 5> kDivergenceKeys{"code", "variant", "metrics", "models", "reason"};
constexpr std::array<std::string_view, 2> kToleranceKinds{"abs", "rel"};

constexpr IntBound kRecordEvery{1, std::numeric_limits<int>::max()};
const Vec3 kDefaultGravityDirection{0.0, 0.0, -1.0};

// The labels a tolerance's `codes` may name: the solver and every registered code ("lammps",
// "lammps (naive)", ...), as the rows' code and variant print them.
std::vector<std::string> code_labels() {
  std::vector<std::string> labels{"solver"};
  for (const ReferenceCode& code : registered_codes()) labels.push_back(code_label(code.name, code.variant));
  return labels;
}

std::vector<std::string_view> model_names(const std::vector<NormalModel>& models) {
  std::vector<std::string_view> names;
  for (NormalModel m : models) names.push_back(to_string(m));
  return names;
}

}  // namespace

TestSection read_test(const Section& root, bool has_sweep) {
  const Section test = root.section("test");
  test.allow_only(kTestKeys);
  TestSection out;
  out.name = test.string("name");
  const std::vector<std::string_view> kind_names = kinds::names();
  if (test.has("kind")) {
    out.kind.name = kind_names[test.reader().choice(*test.find("kind"), test.key("kind"), kind_names)];
  } else if (kinds::find(out.name) != nullptr) {
    out.kind.name = out.name;
  } else {
    test.fail_missing("kind", fmt::format("{} (test.name \"{}\" is not a test kind)",
                                          expect_one_of(kind_names), out.name));
  }
  out.description = test.text_or("description", "");
  if (has_sweep && test.has("case")) {
    test.fail("case", "expected no case label when there is a [sweep] (the sweep names the cases)");
  }
  out.case_label = test.string_or("case", "base");
  return out;
}

std::vector<NormalModel> read_run(const Section& root, Case& c) {
  const Section run = root.section("run");
  run.allow_only(kRunKeys);

  std::vector<NormalModel> every_model;
  for (const auto& word : kNormalModelNames) every_model.push_back(word.value);
  const std::string models_expected = "a non-empty array of " + join(model_names(every_model));
  const toml::node* models_node = run.find("models");
  if (models_node == nullptr) run.fail_missing("models", models_expected);
  const toml::array& array = run.reader().array(*models_node, run.key("models"), models_expected);
  std::vector<NormalModel> models;
  for (std::size_t k = 0; k < array.size(); ++k) {
    const std::string key = fmt::format("{}[{}]", run.key("models"), k);
    const NormalModel m = run.reader().keyword(array[k], key, kNormalModelNames);
    if (std::find(models.begin(), models.end(), m) != models.end()) {
      run.reader().fail_at(array[k], key,
                           fmt::format("expected each model at most once, got \"{}\" again", to_string(m)));
    }
    models.push_back(m);
  }

  const Case defaults;
  c.tangential = run.keyword_or("tangential", kTangentialModeNames, defaults.tangential);
  c.coulomb_reset = run.keyword_or("coulomb_reset", kCoulombResetNames, defaults.coulomb_reset);
  c.no_tension = run.boolean_or("no_tension", defaults.no_tension);
  c.characteristic_velocity =
      run.number_or("characteristic_velocity", kPositive, defaults.characteristic_velocity);
  c.coulomb_load = run.keyword_or("coulomb_load", kCoulombLoadNames, defaults.coulomb_load);
  c.flores_impact_speed = run.keyword_or("flores_impact_speed", kFloresImpactSpeedNames, defaults.flores_impact_speed);
  // physics.md eq. (22): a contact slower than 1% of the velocity scale the file states begins at rest.
  c.flores_rest_speed = run.number_or("flores_rest_speed", kPositive, 0.01 * c.characteristic_velocity);
  c.dt = run.number("dt", kPositive);
  c.duration = run.number("duration", kPositive);
  if (c.dt > c.duration) {
    run.fail("dt", fmt::format("expected a time step no longer than run.duration ({} s), got {}",
                               format_number(c.duration), format_number(c.dt)));
  }
  c.settle_time = run.number_or("settle_time", kNonNegative, defaults.settle_time);
  c.record_every = run.integer_or("record_every", kRecordEvery, defaults.record_every);
  return models;
}

void read_gravity(const Section& root, Case& c) {
  const auto gravity = root.section_if("gravity");
  if (!gravity) return;  // Case defaults: no gravity
  gravity->allow_only(kGravityKeys);
  const double magnitude = gravity->number_or("magnitude", kNonNegative, 0.0);
  c.gravity = magnitude * gravity->direction_or("direction", kDefaultGravityDirection);
  c.gravity_start = gravity->number_or("start_time", kNonNegative, 0.0);
}

void read_observe(const Section& root, Case& c) {
  const auto observe = root.section_if("observe");
  if (!observe) return;  // ObserveParams defaults
  observe->allow_only(kObserveKeys);
  ObserveParams& p = c.observe;
  p.stop_speed = observe->number_or("stop_speed", kPositive, p.stop_speed);
  p.stop_spin = observe->number_or("stop_spin", kPositive, p.stop_spin);
  p.window_start = observe->number_or("window_start", kNonNegative, p.window_start);
  if (p.window_start >= c.duration) {
    observe->fail("window_start",
                  fmt::format("expected a time >= 0 and < run.duration ({} s), got {}",
                              format_number(c.duration), format_number(p.window_start)));
  }
  p.roll_tolerance = observe->number_or("roll_tolerance", kPositive, p.roll_tolerance);
  // physics.md eq. (85b): a threshold written as a fraction of the moving body's launch speed or spin
  // scales with the test (a stop speed of 1e-3 m/s is 1% of a 0.1 m/s launch at low gravity).
  const BodySpec* launched = nullptr;  // the first free body that is not a plate, as the observables choose
  for (const BodySpec& b : c.bodies)
    if (b.motion == Motion::free && b.shape != Shape::plate) {
      launched = &b;
      break;
    }
  auto relative = [&](std::string_view key, std::string_view absolute_key, double launch, std::string_view what,
                      double& into) {
    if (!observe->has(key)) return;
    if (observe->has(absolute_key))
      observe->fail(key, fmt::format("expected either observe.{} or observe.{}, not both", absolute_key, key));
    const double fraction = observe->number(key, kFraction);
    if (launched == nullptr || !(launch > 0.0))
      observe->fail(key, fmt::format("expected a moving body launched with a non-zero {} (the scale of the "
                                     "fraction){}", what,
                                     launched == nullptr ? ", but the scene has no free body"
                                                         : fmt::format(", but {} has none", launched->name)));
    into = fraction * launch;
  };
  const double speed = launched != nullptr ? launched->velocity.norm() : 0.0;
  const double spin = launched != nullptr ? launched->angular_velocity.norm() : 0.0;
  relative("stop_speed_relative", "stop_speed", speed, "speed", p.stop_speed);
  relative("stop_spin_relative", "stop_spin", spin, "angular velocity", p.stop_spin);
  relative("roll_tolerance_relative", "roll_tolerance", speed, "speed", p.roll_tolerance);
  p.saturation_tolerance =
      observe->number_or("saturation_tolerance", kPositive, p.saturation_tolerance);
}

std::vector<Tolerance> read_tolerances(const Section& root, const std::vector<NormalModel>& models,
                                       std::string_view section) {
  std::vector<Tolerance> out;
  const auto tolerances = root.section_if(section);
  if (!tolerances) return out;
  const std::vector<std::string_view> run_models = model_names(models);
  const std::vector<std::string> owned_labels = code_labels();
  const std::vector<std::string_view> labels(owned_labels.begin(), owned_labels.end());
  for (const auto& [name, t] : tolerances->subsections()) {
    t.allow_only(kToleranceKeys);
    Tolerance tol;
    tol.metric = t.find("metric") != nullptr ? t.string("metric") : std::string(name);
    const toml::node* kind = t.find("kind");
    if (kind == nullptr) t.fail_missing("kind", expect_one_of(kToleranceKinds));
    tol.kind = kToleranceKinds[t.reader().choice(*kind, t.key("kind"), kToleranceKinds)];
    tol.value = t.number("value", kPositive);
    if (const toml::node* list = t.find("models")) {
      const std::string expected = "a non-empty array of models from run.models (" + join(run_models) + ")";
      const toml::array& array = t.reader().array(*list, t.key("models"), expected);
      for (std::size_t k = 0; k < array.size(); ++k) {
        const std::string key = fmt::format("{}[{}]", t.key("models"), k);
        const std::string name = t.reader().string(array[k], key);
        if (std::find(run_models.begin(), run_models.end(), name) == run_models.end()) {
          t.reader().fail_at(array[k], key,
                             fmt::format("expected one of the models in run.models ({}), got {}{}",
                                         join(run_models), describe(array[k]),
                                         did_you_mean(name, run_models)));
        }
        if (std::find(tol.models.begin(), tol.models.end(), name) != tol.models.end()) {
          t.reader().fail_at(array[k], key,
                             fmt::format("expected each model at most once, got \"{}\" again", name));
        }
        tol.models.push_back(name);
      }
    }
    if (const toml::node* list = t.find("codes")) {
      const std::string expected = "a non-empty array of code labels (" + join(labels) + ")";
      const toml::array& array = t.reader().array(*list, t.key("codes"), expected);
      for (std::size_t k = 0; k < array.size(); ++k) {
        const std::string key = fmt::format("{}[{}]", t.key("codes"), k);
        const std::string label = t.reader().string(array[k], key);
        if (std::find(labels.begin(), labels.end(), std::string_view(label)) == labels.end()) {
          t.reader().fail_at(array[k], key,
                             fmt::format("expected a code label ({}), got {}{}", join(labels),
                                         describe(array[k]), did_you_mean(label, labels)));
        }
        tol.codes.push_back(label);
      }
    }
    tol.why = t.string("why");
    out.push_back(std::move(tol));
  }
  return out;
}

// Reads an optional array of strings (each non-empty); `what` describes the elements for errors.
std::vector<std::string> read_string_list(const Section& s, std::string_view name, std::string_view what) {
  std::vector<std::string> out;
  const toml::node* list = s.find(name);
  if (list == nullptr) return out;
  const toml::array& array = s.reader().array(*list, s.key(name), fmt::format("a non-empty array of {}", what));
  for (std::size_t k = 0; k < array.size(); ++k)
    out.push_back(s.reader().string(array[k], fmt::format("{}[{}]", s.key(name), k)));
  return out;
}

std::vector<ExpectedDivergence> read_expected_divergences(const Section& root) {
  std::vector<ExpectedDivergence> out;
  const auto divergences = root.section_if("expected_divergences");
  if (!divergences) return out;
  for (const auto& [name, d] : divergences->subsections()) {
    d.allow_only(kDivergenceKeys);
    ExpectedDivergence e;
    e.name = name;
    e.code = d.string("code");
    e.variant = d.text_or("variant", "");
    e.metrics = read_string_list(d, "metrics", "metric names");
    e.models = read_string_list(d, "models", "model names");
    e.reason = d.string("reason");
    out.push_back(std::move(e));
  }
  return out;
}

std::map<std::string, std::string> read_notes(const Section& root) {
  std::map<std::string, std::string> out;
  const auto notes = root.section_if("notes");
  if (!notes) return out;
  for (const Entry& e : in_file_order(notes->table())) {
    out[e.key] = notes->reader().string(*e.node, notes->key(e.key));
  }
  return out;
}

}  // namespace demcheck::scenario_detail
