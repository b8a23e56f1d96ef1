// The Bullet reference: one world per case, all cases of a group in this process.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "demcheck/bullet/bullet.h"
#include "demcheck/bullet/world.h"

namespace demcheck::bullet {

RunOutput run_case(const Case& c) {
  RunOutput out;
  for (const BodySpec& b : c.bodies) out.trajectory.body_names.push_back(b.name);
  if (const std::string reason = unavailable_reason(c); !reason.empty()) {
    out.status = "unavailable";
    out.log = reason;
    return out;
  }
  out.given = given_parameters(c);
  try {
    CaseWorld world(c);
    // Gravity switched on later (Case::gravity_start, counted from the launch) is off until then.
    const bool delayed_gravity = c.gravity_start > 0.0;
    if (delayed_gravity) world.set_gravity(Vec3::Zero());
    const long settle_steps = std::lround(c.settle_time / c.dt);
    for (long n = 0; n < settle_steps; ++n) world.step();
    if (c.settle_time > 0.0) world.launch();
    // Steps are counted, not accumulated in time, so every code sees the same number of steps.
    const long steps = std::lround(c.duration / c.dt);
    const long gravity_step = std::lround(c.gravity_start / c.dt);
    out.trajectory.frames.reserve(static_cast<std::size_t>(steps / c.record_every + 2));
    // Frame n is the state after n steps with the contacts of step n + 1 (detected at that state),
    // so the last frame costs one step beyond the duration.
    for (long n = 0; n <= steps; ++n) {
      if (delayed_gravity && n == gravity_step) world.set_gravity(c.gravity);
      if (n % c.record_every == 0 || n == steps)
        out.trajectory.frames.push_back(world.step_recorded(static_cast<double>(n) * c.dt));
      else
        world.step();
    }
  } catch (const std::exception& e) {
    out.status = "failed";
    out.log = fmt::format("Bullet world threw: {}", e.what());
  }
  return out;
}

namespace {

std::string describe_pairs(const Case& c) {
  std::string text;
  for (std::size_t a = 0; a < c.bodies.size(); ++a)
    for (std::size_t b = a + 1; b < c.bodies.size(); ++b) {
      const PairCoefficients p = pair_coefficients(c, static_cast<int>(a), static_cast<int>(b));
      text += fmt::format(" [{}-{}: e={:g} mu={:g} rolling_length={:g} m spinning_length={:g} m]", c.bodies[a].name,
                          c.bodies[b].name, p.restitution, p.friction, p.rolling_length, p.spinning_length);
    }
  return text;
}

// What Bullet receives of a case beyond its label: the mapped pair coefficients, at full
// precision. Within one group (one scenario file) cases of the same label differ only in the normal
// model, which Bullet does not have; it reaches Bullet only through these coefficients (the spin
// length uses the model's static contact radius), so equal keys mean equal worlds.
std::string input_key(const Case& c) {
  std::string key = c.label;
  for (std::size_t a = 0; a < c.bodies.size(); ++a)
    for (std::size_t b = a + 1; b < c.bodies.size(); ++b) {
      const PairCoefficients p = pair_coefficients(c, static_cast<int>(a), static_cast<int>(b));
      key += fmt::format("|{:.17g},{:.17g},{:.17g},{:.17g}", p.restitution, p.friction, p.rolling_length,
                         p.spinning_length);
    }
  return key;
}

}  // namespace

std::vector<RunOutput> run_group(const std::vector<Case>& group, const ReferenceContext& context) {
  std::vector<RunOutput> outputs;
  std::filesystem::create_directories(context.work_dir);
  const std::string log_path = (std::filesystem::path(context.work_dir) / "bullet.log").string();
  std::ofstream log(log_path);
  log << "# " << version() << ": rigid-body limit, the normal model of each case is ignored\n";
  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, std::size_t> first_run;  // input key -> index in outputs
  for (const Case& c : group) {
    const std::string key = input_key(c);
    if (const auto twin = first_run.find(key); twin != first_run.end()) {
      outputs.push_back(outputs[twin->second]);
      log << fmt::format("{} {} model={}: same Bullet input as model={}, result reused\n", c.test, c.label,
                         to_string(c.model), to_string(group[twin->second].model));
      continue;
    }
    first_run[key] = outputs.size();
    RunOutput out = run_case(c);
    if (out.status == "failed") out.log += fmt::format(" (log: {}; in process, no input file)", log_path);
    log << fmt::format("{} {} model={} status={}{}{}\n", c.test, c.label, to_string(c.model), out.status,
                       describe_pairs(c), out.log.empty() ? "" : " reason: " + out.log);
    outputs.push_back(std::move(out));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (RunOutput& out : outputs) out.wall_seconds = wall / static_cast<double>(outputs.size());
  return outputs;
}

std::string version() {
  const int v = btGetVersion();
  return fmt::format("Bullet {}.{:02d} (float64, in process)", v / 100, v % 100);
}

// What the rigid world expresses (docs/references/bullet.md). A rigid contact has no stiffness, so
// the normal model, the tangential history and the Coulomb reset rule change nothing in it; finer
// limits are checked per case by unavailable_reason.
Capabilities capabilities() {
  Capabilities c;
  c.features = {"kind:stack", "kind:cohesion", "kind:normal_impact", "kind:oblique_impact", "kind:sliding", "kind:rolling", "kind:spinning",
                "normal:hooke", "normal:hertz", "normal:flores", "tangential:multistep", "tangential:onestep",
                "coulomb_reset:spring", "coulomb_reset:spring_and_dashpot", "no_tension", "lock_rotation", "shape:sphere",
                "shape:plate", "shape:box", "motion:free", "motion:fixed", "plates:many", "rolling_friction",
                "spinning_friction", "settle", "gravity_start"};
  c.reasons = {
      {"kind:settling", "a settling bed is not mapped to Bullet: the adapter steps its rigid world at the DEM time "
                        "step, and a 255-body bed had not ended after 11 minutes (the solver settles it in 4 s)"},
      {"cohesion:constant", "Bullet has no cohesion: a rigid contact cannot attract"},
      {"cohesion:dmt", "Bullet has no cohesion: a rigid contact cannot attract"},
      {"cohesion:perko", "Bullet has no cohesion: a rigid contact cannot attract"},
      {"motion:prescribed", "prescribed motion is not implemented in the Bullet adapter"},
      {"stop_when_settled", "the Bullet adapter has no [stop] on kinetic energy"},
  };
  return c;
}

ReferenceCode reference_code() {
  ReferenceCode code;
  code.name = "bullet";
  code.description =
      "the rigid-body limit: Bullet's impulse-based rigid solver (no overlap, no contact stiffness), not a soft "
      "contact; every normal model gives the same result";
  code.run_group = &run_group;
  code.capabilities = capabilities();
  code.missing = [] { return std::string(); };  // linked in process
  code.one_group_per_scenario = true;
  code.version = &version;
  // Scheduling hint (measured): ~5 us per case and step (the stack: 5.5 s for 1e6 steps).
  code.case_step_seconds = 5e-6;
  return code;
}

}  // namespace demcheck::bullet
