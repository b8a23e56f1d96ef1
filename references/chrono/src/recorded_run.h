// What one recorded CSV row says about its run, before it is matched to one of our cases: which test,
// which Chrono system and tangential mode, which model, and the run's parameters (from the row where
// it records them, else from data/README.md, which says the driver set each test up as physics.md sec. 7 does).
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "csv_table.h"
#include "demcheck/core/case.h"

namespace demcheck::chrono {

struct RecordedTest;  // recorded_tests.h

constexpr double kNotRecorded = std::numeric_limits<double>::quiet_NaN();

// The recorded run's parameters. NaN = the run does not say (then nothing is compared).
struct RecordedSettings {
  double restitution = kNotRecorded;
  double friction = kNotRecorded;           // mu_s
  double rolling_friction = kNotRecorded;   // mu_r
  double spinning_friction = kNotRecorded;  // mu_t
  double speed = kNotRecorded;              // launch speed of each free body [m/s] (test 4: the normal speed)
  double angle_deg = kNotRecorded;          // test 4: impact angle from the normal
  double spin = kNotRecorded;               // launch angular speed [rad/s]
  double gravity = kNotRecorded;            // [m/s^2] (test 2: pull / mass)
  double cohesion_force = 0.0;              // constant cohesion [N]; 0 = none
  double radius = 0.5;                      // README: sphere diameter 1 m
  double mass = 1.0;                        // README: 1 kg (sphere and box)
  double box_edge = 1.0;                    // README: the box of test 5 is a 1 m cube
  double young = 0.5e6;                     // README: E = 0.5 MPa
  double poisson = 0.3;                     // README: nu = 0.3
  double dt = 1e-5;                         // README: 1e-5 s
  double characteristic_velocity = 1.0;     // README: 2 m/s for test 3, 1 m/s otherwise
  std::string shape = "sphere";             // moving body: "sphere", "box", "sphere_norot"
  bool plate = false;                       // a plate body takes part
  double plate_thickness = 1.0;             // README: 40 x 1 x 40 m box; test 7 records plateT
  bool onestep = true;                      // tangential mode OneStep (else MultiStep)
  bool clips_tension = false;               // the sequential ChSystemSMC clips F_n >= 0 (README)
};

struct RecordedRun {
  std::string source;                  // "t3_mc.csv:12"
  const RecordedTest* test = nullptr;  // which recorded test (recorded_tests.h)
  std::string backend;                 // "mc" | "seq"
  std::string mode;                    // "OneStep" | "MultiStep"
  NormalModel model = NormalModel::hooke;
  std::optional<double> sweep_value;   // test 2: g; test 3: e; test 4: phi; none otherwise
  std::string variant;                 // "mc/OneStep/plate 100 m", ...
  RecordedSettings settings;
};

// Parses the identifying cells and the parameters of one row (errors name file and line).
RecordedRun read_run(const CsvTable& table, const CsvRow& row, const RecordedTest& test);

// What one recorded test's rows say of their run beyond the common columns: the settings the file
// does not record (data/README.md), the sweep value, and the variant's qualifier (preset to the
// file-name qualifier where the test uses it). One per test, named in recorded_tests.cpp.
using ReadSettings = void (*)(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);
void cohesion_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);
void normal_impact_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);
void oblique_impact_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);
void sliding_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);
void rolling_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);
void spinning_settings(const CsvTable& table, const CsvRow& row, RecordedRun& run, std::string& qualifier);

// Where the recorded run differs from our case, one line each ("e: recorded 0.9, our case 1").
// `defining` is set when a difference is in the scenario itself (e, mu, speeds, g, shape, cohesion)
// rather than in how the code represents it (plate body, tangential mode, tension clip).
std::vector<std::string> compare_parameters(const RecordedSettings& recorded, const Case& c, bool& defining);

}  // namespace demcheck::chrono
