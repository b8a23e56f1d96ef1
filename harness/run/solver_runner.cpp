// The adapter from the scenario value to the solver library, and from its state to a Trajectory.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/run/solver_runner.h"
#include "demcheck/parameterisation/parameterisation.h"
#include "demcheck/solver/particles.h"
#include "demcheck/solver/system.h"

namespace demcheck {

namespace {

solver::Body to_solver_body(const BodySpec& spec, const Case& c) {
  solver::Body b;
  b.name = spec.name;
  b.shape = spec.shape;
  b.motion = spec.motion;
  b.material = c.materials.at(spec.material);
  b.radius = spec.radius;
  b.mass = spec.mass;
  b.half_extents = spec.half_extents;
  b.corner_radius = spec.corner_radius;
  b.position = spec.position;
  b.velocity = spec.velocity;
  b.angular_velocity = spec.angular_velocity;
  b.plate_normal = spec.normal;
  b.lock_rotation = spec.lock_rotation;
  return b;
}

solver::Settings to_solver_settings(const Case& c) {
  solver::Settings s;
  s.model = c.model;
  s.tangential = c.tangential;
  s.coulomb_reset = c.coulomb_reset;
  s.no_tension = c.no_tension;
  s.coulomb_load = c.coulomb_load;
  s.flores_impact_speed = c.flores_impact_speed;
  s.flores_rest_speed = c.flores_rest_speed;
  s.characteristic_velocity = c.characteristic_velocity;
  s.dt = c.dt;
  s.gravity = c.gravity;
  // Gravity acts while settling unless it is switched on later, counted from the launch.
  s.gravity_start = c.gravity_start > 0.0 ? c.settle_time + c.gravity_start : 0.0;
  return s;
}

void add_contacts(Frame& f, const std::vector<solver::ContactRecord>& contacts) {
  f.contacts.reserve(contacts.size());
  for (const solver::ContactRecord& r : contacts) {
    f.contacts.push_back({r.key.body_i, r.key.body_j, r.key.point, r.overlap, r.normal, r.normal_force,
                          r.cohesion_force, r.tangential_force, r.rolling_torque, r.spinning_torque, r.sliding});
  }
}

Frame record(const solver::System& system, double launch_time) {
  Frame f;
  f.time = system.time() - launch_time;
  const auto& bodies = system.bodies();
  const auto& loads = system.loads();
  f.bodies.resize(bodies.size());
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    f.bodies[k] = {bodies[k].position, bodies[k].velocity, bodies[k].angular_velocity, loads[k].force,
                   loads[k].torque};
  }
  add_contacts(f, system.contacts());
  return f;
}

Frame record(const solver::ParticleSystem& system, double launch_time) {
  Frame f;
  f.time = system.time() - launch_time;
  const auto& loads = system.loads();
  f.bodies.resize(system.size());
  for (std::size_t k = 0; k < system.size(); ++k) {
    const int b = static_cast<int>(k);
    f.bodies[k] = {system.position(b), system.velocity(b), system.angular_velocity(b), loads[k].force,
                   loads[k].torque};
  }
  add_contacts(f, system.contacts());
  return f;
}

// The restitution the pair's normal spring and dashpot imply (given.h's e_n; the inversions are the
// parameterisation's, applied to the solver's own k_n and g_n).
double implied_restitution(NormalModel model, const solver::PairLaw& pair) {
  const double k = pair.law.normal.stiffness, g = pair.law.normal.damping, m = pair.properties.mass_eff;
  switch (model) {
    case NormalModel::hooke: return parameterisation::hooke_restitution(m, k, g);
    case NormalModel::hertz: return parameterisation::hertz_restitution(m, k, g);
    case NormalModel::flores: return parameterisation::flores_restitution(k, g);
  }
  return std::nan("");
}

}  // namespace

std::vector<GivenParameter> solver_given(const Case& c) {
  std::vector<GivenParameter> given;
  std::vector<solver::Body> bodies;
  for (const BodySpec& spec : c.bodies) bodies.push_back(to_solver_body(spec, c));
  const solver::Settings settings = to_solver_settings(c);
  const bool hooke = c.model == NormalModel::hooke;
  const std::string stiffness_unit = hooke ? "N/m" : "N/m^1.5";
  const std::string damping_unit =
      hooke ? "N s/m" : (c.model == NormalModel::flores ? "N/m^1.5" : "N s/m^1.25");
  for (const ContactType& type : contact_types(c)) {
    const solver::PairLaw pair = solver::make_pair_law(bodies[type.i], bodies[type.j], settings);
    const solver::PairCoefficients& mixed = pair.coefficients;
    auto add = [&](const std::string& name, const std::string& keyword, double value, const std::string& unit,
                   double normalised) {
      given.push_back({type.name, name, keyword, value, unit, normalised, given_definition(name, c.model)});
    };
    auto same = [&](const std::string& name, const std::string& keyword, double value, const std::string& unit) {
      add(name, keyword, value, unit, value);
    };
    same("k_n", "NormalParameters::stiffness", pair.law.normal.stiffness, stiffness_unit);
    same("g_n", "NormalParameters::damping", pair.law.normal.damping, damping_unit);
    add("e_n", "PairCoefficients::restitution", mixed.restitution, "-", implied_restitution(c.model, pair));
    same("k_t", "TangentialParameters::stiffness", pair.law.tangential.stiffness, stiffness_unit);
    same("g_t", "TangentialParameters::damping", pair.law.tangential.damping, hooke ? "N s/m" : "N s/m^1.25");
    same("mu_s", "PairCoefficients::friction", mixed.friction, "-");
    if (mixed.rolling_friction > 0.0) same("mu_r", "PairCoefficients::rolling_friction", mixed.rolling_friction, "-");
    if (mixed.spinning_friction > 0.0)
      same("mu_t", "PairCoefficients::spinning_friction", mixed.spinning_friction, "-");
  }
  return given;
}

namespace {

// The fastest approach a case can have (physics.md eq. (61a)): the largest relative speed of two
// bodies' surface points at the launch, |v_i - v_j| + |w_i| r_i + |w_j| r_j, plus what gravity can add
// in a fall across the height H that the bodies' positions span along g, sqrt(2 |g| H).
double fastest_approach(const Case& c) {
  auto reach = [](const BodySpec& b) { return b.shape == Shape::sphere ? b.radius : b.half_extents.norm(); };
  double fastest = 0.0;
  for (std::size_t i = 0; i < c.bodies.size(); ++i)
    for (std::size_t j = i + 1; j < c.bodies.size(); ++j) {
      const BodySpec& a = c.bodies[i];
      const BodySpec& b = c.bodies[j];
      const double spin = (a.shape == Shape::plate ? 0.0 : a.angular_velocity.norm() * reach(a)) +
                          (b.shape == Shape::plate ? 0.0 : b.angular_velocity.norm() * reach(b));
      fastest = std::max(fastest, (a.velocity - b.velocity).norm() + spin);
    }
  const double g = c.gravity.norm();
  if (g == 0.0 || c.bodies.empty()) return fastest;
  const Vec3 down = c.gravity / g;
  double lowest = c.bodies.front().position.dot(down), highest = lowest;
  for (const BodySpec& b : c.bodies) {
    lowest = std::min(lowest, b.position.dot(down));
    highest = std::max(highest, b.position.dot(down));
  }
  return fastest + std::sqrt(2.0 * g * (highest - lowest));
}

// The time-step check (physics.md sec. 6.3), settling, the launch, then the recorded run: the same for both paths.
template <class Path>
void run_steps(Path& system, const Case& c, RunOutput& out) {
  const double impact_speed = fastest_approach(c);
  const double contact_time = system.shortest_contact_time(impact_speed);
  if (c.dt > contact_time / kStepsPerContactTime) {
    out.warnings.push_back(fmt::format(
        "{}: run.dt = {:g} s is larger than t_c/15 = {:g} s of the stiffest contact, undamped, at the fastest "
        "approach the case can have ({:g} m/s; physics.md sec. 6.3)",
        c.source_file, c.dt, contact_time / kStepsPerContactTime, impact_speed));
  }
  const bool settle = c.settle_time > 0.0;
  const long settle_steps = std::lround(c.settle_time / c.dt);
  for (long n = 0; n < settle_steps; ++n) system.step();
  const double launch_time = system.time();
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (settle && c.bodies[k].motion == Motion::free)
      system.launch(static_cast<int>(k), c.bodies[k].velocity, c.bodies[k].angular_velocity);
  // Steps are counted, not accumulated in time, so every code sees the same number of steps.
  const long steps = std::lround(c.duration / c.dt);
  out.trajectory.frames.reserve(static_cast<std::size_t>(steps / c.record_every + 2));
  // [stop]: checked on the state the forces were evaluated on. The settled state is recorded, the run
  // goes on for hold_time and records its last state.
  auto settled_at = [&](long n) {
    return c.stop.enabled && n % c.stop.check_every == 0 && system.time() - launch_time >= c.stop.min_time &&
           system.kinetic_energy() < c.stop.kinetic_energy;
  };
  long end = steps;
  bool settled = false;
  system.compute_forces();
  for (long n = 0; n <= end; ++n) {  // the forces of step n are evaluated here
    const bool now_settled = !settled && settled_at(n);
    if (now_settled) {
      settled = true;
      end = std::min(steps, n + std::lround(c.stop.hold_time / c.dt));
    }
    if (n % c.record_every == 0 || n == end || now_settled) out.trajectory.frames.push_back(record(system, launch_time));
    if (n == end) break;
    system.advance();  // integrate, then the forces of step n + 1
  }
}

}  // namespace

bool many_body_path_holds(const Case& c) {
  return std::none_of(c.bodies.begin(), c.bodies.end(),
                      [](const BodySpec& b) { return b.shape == Shape::box || b.lock_rotation; });
}

// A bed in a container has too many bodies for System's every-pair loop; everything else runs through it.
RunOutput run_solver(const Case& c) {
  return run_solver(c, c.container ? SolverPath::many_body : SolverPath::two_body);
}

RunOutput run_solver(const Case& c, SolverPath path, int threads) {
  RunOutput out;
  try {
    out.given = solver_given(c);
  } catch (const std::exception&) {
    // a pairing the solver refuses: the run below fails with the reason
  }
  std::vector<solver::Body> bodies;
  const bool settle = c.settle_time > 0.0;
  for (const BodySpec& spec : c.bodies) {
    bodies.push_back(to_solver_body(spec, c));
    // Free bodies settle at rest; fixed and prescribed ones keep their motion throughout.
    if (settle && spec.motion == Motion::free) {
      bodies.back().velocity = Vec3::Zero();
      bodies.back().angular_velocity = Vec3::Zero();
    }
    out.trajectory.body_names.push_back(spec.name);
  }
  try {
    if (path == SolverPath::two_body) {
      solver::System system(std::move(bodies), to_solver_settings(c));
      run_steps(system, c, out);
    } else {
      solver::ParticleSystem many(std::move(bodies), to_solver_settings(c), {threads, 0.0});
      run_steps(many, c, out);
    }
  } catch (const std::exception& e) {
    out.status = "failed";
    out.log = e.what();
  }
  return out;
}

}  // namespace demcheck
