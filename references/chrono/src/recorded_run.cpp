// Reading one recorded row's identity and parameters. The values that the CSV does not record come
// from data/README.md ("set up each test as physics.md sec. 7 describes") and physics.md sec. 7's parameters; each is
// named with its source below.
#include <filesystem>

#include <fmt/format.h>

#include "recorded_run.h"
#include "recorded_tests.h"

namespace demcheck::chrono {

namespace {

// physics.md sec. 7 parameters (the README's driver follows it): parameters the CSV files do not repeat.
constexpr double kStandardGravity = 9.81;        // tests 5-7 [m/s^2]
constexpr double kObliqueFriction = 0.3;         // test 4 (README: mu = 0.3)
constexpr double kObliqueNormalSpeed = 1.0;      // test 4 (README: v_n = 1 m/s)
constexpr double kImpactSpeed = 1.0;             // test 3 (README: head-on, +-1 m/s)
constexpr double kImpactCharacteristicVelocity = 2.0;  // test 3 (README: 2 m/s)
constexpr double kSlidingFriction = 0.5;         // test 5
constexpr double kSlidingSpeed = 5.0;            // test 5
constexpr double kRollingFriction = 0.3;         // test 6 (sliding friction)
constexpr double kRollingSpeed = 1.0;            // test 6
constexpr double kSpinningFriction = 0.2;        // test 7
constexpr double kSpinningSpeed = 1.0;           // test 7 [rad/s]

NormalModel model_of(const CsvTable& table, const CsvRow& row) {
  const std::string& name = cell(table, row, "model");
  if (name == "Hooke") return NormalModel::hooke;
  if (name == "Hertz") return NormalModel::hertz;
  if (name == "Flores") return NormalModel::flores;
  fail_at(table, row.line, "column model: expected Hooke, Hertz or Flores, got \"" + name + "\"");
}

// File-name parts after "tN_backend" that the row's own columns do not already explain
// ("t4_mc_e0.9.csv" -> "e0.9", "t6_mc_v2.csv" -> "v2"); tests 5 and 7 name their extras by content.
std::string file_qualifier(const CsvTable& table) {
  const std::string stem = std::filesystem::path(table.file_name).stem().string();
  std::size_t at = stem.find('_');
  if (at == std::string::npos) return "";
  at = stem.find('_', at + 1);
  return at == std::string::npos ? "" : stem.substr(at + 1);
}

}  // namespace

void cohesion_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string&) {
  RecordedSettings& s = run.settings;
  s.cohesion_force = number(table, row, "adhesion_N");
  s.gravity = number(table, row, "pull_N") / s.mass;  // the pull on the 1 kg sphere as our g
  run.sweep_value = s.gravity;
}

void normal_impact_settings(const CsvTable&, const CsvRow&, RecordedRun& run, std::string&) {
  RecordedSettings& s = run.settings;
  s.speed = kImpactSpeed;
  s.gravity = 0.0;
  s.characteristic_velocity = kImpactCharacteristicVelocity;
  run.sweep_value = s.restitution;
}

void oblique_impact_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string&) {
  RecordedSettings& s = run.settings;
  s.friction = kObliqueFriction;
  s.speed = kObliqueNormalSpeed;
  s.angle_deg = number(table, row, "phi_deg");
  s.gravity = 0.0;
  s.plate = true;
  run.sweep_value = s.angle_deg;
}

void sliding_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier) {
  RecordedSettings& s = run.settings;
  s.friction = kSlidingFriction;
  s.speed = kSlidingSpeed;
  s.gravity = kStandardGravity;
  s.plate = true;
  s.shape = cell(table, row, "shape");
  if (s.shape != "box" && s.shape != "sphere_norot")
    fail_at(table, row.line, "column shape: expected box or sphere_norot, got \"" + s.shape + "\"");
  if (s.shape == "sphere_norot") qualifier = "sphere no rotation";
}

void rolling_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string&) {
  RecordedSettings& s = run.settings;
  s.friction = kRollingFriction;
  s.rolling_friction = number(table, row, "mu_r");
  s.speed = kRollingSpeed;
  s.gravity = kStandardGravity;
  s.plate = true;
}

void spinning_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier) {
  RecordedSettings& s = run.settings;
  s.spinning_friction = kSpinningFriction;
  s.spin = kSpinningSpeed;
  s.gravity = kStandardGravity;
  s.plate = true;
  s.plate_thickness = number(table, row, "plateT");
  qualifier = fmt::format("plate {} m", s.plate_thickness);
}

RecordedRun read_run(const CsvTable& table, const CsvRow& row, const RecordedTest& test) {
  RecordedRun run;
  run.source = table.file_name + ":" + std::to_string(row.line);
  run.test = &test;
  run.backend = cell(table, row, "backend");
  if (run.backend != "mc" && run.backend != "seq")
    fail_at(table, row.line, "column backend: expected mc or seq, got \"" + run.backend + "\"");
  run.mode = cell(table, row, "mode");
  if (run.mode != "OneStep" && run.mode != "MultiStep")
    fail_at(table, row.line, "column mode: expected OneStep or MultiStep, got \"" + run.mode + "\"");
  run.model = model_of(table, row);

  RecordedSettings& s = run.settings;
  s.restitution = number(table, row, "e_in");
  s.onestep = run.mode == "OneStep";
  s.clips_tension = run.backend == "seq";
  std::string qualifier = test.file_qualifier ? file_qualifier(table) : "";
  if (test.settings != nullptr) test.settings(table, row, run, qualifier);
  run.variant = run.backend + "/" + run.mode + (qualifier.empty() ? "" : "/" + qualifier);
  return run;
}

}  // namespace demcheck::chrono
