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
  TestKind kind = TestKind::normal_impact;
  std::string backend;                 // "mc" | "seq"
  std::string mode;                    // "OneStep" | "MultiStep"
  NormalModel model = NormalModel::hooke;
  std::optional<double> sweep_value;   // test 2: g; test 3: e; test 4: phi; none otherwise
  std::string variant;                 // "mc/OneStep/plate 100 m", ...
  RecordedSettings settings;
};

// Parses the identifying cells and the parameters of one row (errors name file and line).
RecordedRun read_run(const CsvTable& table, const CsvRow& row, TestKind kind);

// "t3" -> normal_impact, ... (physics.md sec. 7 numbering); nullopt for anything else.
std::optional<TestKind> test_of_id(const std::string& id);

// Where the recorded run differs from our case, one line each ("e: recorded 0.9, our case 1").
// `defining` is set when a difference is in the scenario itself (e, mu, speeds, g, shape, cohesion)
// rather than in how the code represents it (plate body, tangential mode, tension clip).
std::vector<std::string> compare_parameters(const RecordedSettings& recorded, const Case& c, bool& defining);

}  // namespace demcheck::chrono
