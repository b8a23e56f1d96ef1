// The scenario value: what a scenario file says, validated and expanded into cases.
// One Case is one simulation (one model, one sweep value). Every code (solver, references) consumes
// a Case; nothing downstream re-reads the TOML file.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demcheck/core/vocabulary.h"

namespace demcheck {

// A test kind, by the name it is registered under (harness/kinds/registry.cpp): "normal_impact", ...
// What a kind observes, predicts, keeps and draws lives in its folder harness/kinds/<name>/; a code
// sees only this name (its allow-list, capabilities.h) and the data of the Case.
struct TestKind {
  std::string name;
  friend bool operator==(const TestKind&, const TestKind&) = default;
};

inline const std::string& to_string(const TestKind& k) { return k.name; }

struct BodySpec {
  std::string name;
  Shape shape = Shape::sphere;
  Motion motion = Motion::free;
  std::string material;            // key into Case::materials
  double radius = 0.0;             // sphere [m]
  double mass = 0.0;               // sphere, box [kg]
  Vec3 half_extents = Vec3::Zero();  // box [m]
  double corner_radius = 0.1;      // box: curvature radius of each corner contact [m]
  Vec3 position = Vec3::Zero();    // sphere/box centre; a point on the plate
  Vec3 normal = Vec3::UnitZ();     // plate: unit outward normal (the side bodies live on)
  Vec3 velocity = Vec3::Zero();    // [m/s]
  Vec3 angular_velocity = Vec3::Zero();  // [rad/s]
  bool lock_rotation = false;      // the body translates only: its angular velocity stays zero
  std::string rest_on;             // a sphere placed at rest on this plate or fixed sphere, at its
                                   // model's static overlap (docs/scenarios.md); "" = at `position`
};

// A tolerance on one metric, as stated in the scenario file. Models not listed are reported
// (status "info"), not asserted.
struct Tolerance {
  std::string metric;              // the key `metric`, else the table's name
  std::string kind = "abs";        // "abs" | "rel"
  double value = 0.0;
  std::vector<std::string> models; // empty = all models
  std::vector<std::string> codes;  // empty = every code; else code labels, "lammps" or "lammps (naive)"
  std::string why;                 // the reason for the value, as written in the file
};

// Parameters of observable extraction (harness/observables), per test kind. All optional with the
// defaults documented in docs/scenarios.md.
struct ObserveParams {
  double stop_speed = 1e-3;        // [m/s] a body has stopped once its speed stays below this
  double stop_spin = 1e-3;         // [rad/s] a body has stopped spinning below this
  double window_start = 0.0;       // [s] torque statistics start here (skip the settling transient)
  double roll_tolerance = 1e-3;    // [m/s] |v - w r| below this counts as rolling without slip
  double saturation_tolerance = 1e-3;  // relative: omega' within this of its plateau is saturated
};

// [stop]: the bodies count as settled at the first check (every check_every steps, from min_time on)
// at which the kinetic energy of the free bodies, sum 1/2 m v^2 + 1/2 I w^2, is below
// `kinetic_energy` (the paper's piling bed settles to 1e-9 J; physics.md sec. 8); the run goes on for hold_time
// (the window the settled bed's mean load is measured over) and ends. run.duration is then the
// longest the run may take.
struct StopWhenSettled {
  bool enabled = false;
  double kinetic_energy = 1e-9;    // [J]
  double min_time = 0.0;           // [s] after the launch: not before the bed has fallen
  int check_every = 100;           // [steps]
  double hold_time = 0.0;          // [s] run on after settling
};

// [cloud]: a seeded random cloud of non-overlapping spheres (solver/insertion.h), expanded into
// Case::bodies after the [bodies.*] ones as NAME_0, NAME_1, ... Kept for the report.
struct CloudParams {
  std::string name;                // body name prefix; empty = no cloud
  std::string material;
  double density = 0.0;            // [kg/m^3]: mass = density 4/3 pi r^3
  CloudSpec spec;             // count, region, radii, seed: what random_cloud places
  std::size_t first_body = 0;      // index of NAME_0 in Case::bodies
};

struct Case {
  std::string source_file;         // scenario file it came from
  std::string test;                // results.json "test", e.g. "normal_impact"
  TestKind kind;                   // [test] kind
  bool container = false;          // a bed of many bodies in a container of plates (declared by its
                                   // kind): its observables read the bodies' states and the sphere
                                   // pairs, never a wall contact; the solver runs it on its many-body path
  std::string label;               // results.json "case", e.g. "e=0.50"
  std::string sweep_name;          // e.g. "e" (empty if no sweep)
  double sweep_value = 0.0;

  NormalModel model = NormalModel::hooke;
  TangentialMode tangential = TangentialMode::multistep;
  CoulombReset coulomb_reset = CoulombReset::spring;  // what the Coulomb clip does to delta_t (types.h)
  bool no_tension = false;         // clamp F_n >= 0 (physics.md eq. (24))
  CoulombLoad coulomb_load = CoulombLoad::repulsive;  // the load of the Coulomb limit with cohesion (eq. (33))
  FloresImpactSpeed flores_impact_speed = FloresImpactSpeed::approach;  // Flores' v_o (eq. (22))
  double flores_rest_speed = 0.01; // [m/s] a contact that begins slower than this is resting: v_o = v_c
                                   // (eq. (22)); the file's default is 0.01 v_c
  double characteristic_velocity = 1.0;  // v_c [m/s] of the Hooke stiffness (physics.md eq. (14))

  double dt = 1e-5;                // [s]
  double duration = 1.0;           // [s] after the launch at t = 0
  double settle_time = 0.0;        // [s] before t = 0 the free bodies settle at rest under gravity;
                                   //     they receive their velocities at t = 0 (the launch)
  int record_every = 1;            // keep every n-th step in the trajectory
  Vec3 gravity = Vec3::Zero();     // [m/s^2]
  double gravity_start = 0.0;      // [s] gravity acts from this time on (test 2); 0 = also while settling

  std::map<std::string, Material> materials;
  std::vector<BodySpec> bodies;
  CloudParams cloud;
  StopWhenSettled stop;
  ObserveParams observe;
};

// A known, explained difference of one code from the closed form or from another code: rows of that
// code and metric that would fail are recorded as "expected_divergence" with `reason`.
struct ExpectedDivergence {
  std::string name;                // the table key in the file
  std::string code;                // e.g. "yade", "lammps", "bullet", "chrono-recorded"
  std::string variant;             // e.g. "naive"; "" = the code's standard mapping
  std::vector<std::string> metrics;  // empty = every metric
  std::vector<std::string> models;   // empty = every model
  std::string reason;
};

// A published value of one metric ([literature.METRIC]): every code's value on the cases and models
// it names is graded against it (rows with reference "literature"), the uncertainty as tolerance.
struct LiteratureValue {
  std::string metric;              // the key `metric`, else the table's name
  double value = 0.0;              // the published value
  double uncertainty = 0.0;        // absolute, or relative to |value| when `relative`
  bool relative = false;           // given as `relative_uncertainty`
  std::vector<std::string> cases;  // case labels ("sweep" for a sweep-level metric); empty = every case
  std::vector<std::string> models; // empty = every model of run.models
  std::string source;              // the citation, as written in the file
  std::string why;                 // the reason for the uncertainty (its rounding, ...); may be empty
};

// A choice of a scenario's cases by their labels: every case, or those listed (none when empty).
struct CaseChoice {
  bool all = false;
  std::vector<std::string> labels{};
};

inline bool chooses(const CaseChoice& choice, const std::string& label) {
  if (choice.all) return true;
  for (const std::string& l : choice.labels)
    if (l == label) return true;
  return false;
}

// [report]: whose trajectories the report keeps for its pictures, and compares between codes.
// Unset: the default of the scenario's kind (harness/kinds/<kind>/kind.cpp).
struct ReportChoice {
  std::optional<CaseChoice> keep_trajectories;
  std::optional<CaseChoice> compare_trajectories;
};

struct Scenario {
  std::string source_file;
  std::string test;
  TestKind kind;
  std::string description;
  std::vector<Case> cases;         // models x sweep values, in file order
  std::vector<Tolerance> tolerances;        // against the closed forms
  std::vector<Tolerance> cross_tolerances;  // one code against another (same metric, same case)
  std::vector<ExpectedDivergence> expected_divergences;
  std::map<std::string, std::string> notes;  // metric -> explanation written in the file
  ReportChoice report;
  std::vector<LiteratureValue> literature;  // published values ([literature.METRIC])
};

}  // namespace demcheck
