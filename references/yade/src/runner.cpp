// The YADE reference: one process per group (`yade -j1 -n -x script.py` in the group's folder).
// Several YADE processes may run at once: each binds its TCP console (9000+) and XML-RPC (21000+)
// ports by trying the next port when one is taken (yade/remote.py), measured with two at once
// (9000/21000 and 9001/21001); so no lock is needed.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <fmt/format.h>

#include "demcheck/core/file_io.h"
#include "demcheck/core/subprocess.h"
#include "demcheck/yade/yade.h"

namespace demcheck::yade {

std::string yade_program() {
  const char* env = std::getenv("DEMCHECK_YADE");
  return env != nullptr && *env != '\0' ? env : "yade";
}

namespace {

bool executable(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  return !find_in_path(program).empty();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<RunOutput> run_group(const std::vector<Case>& group, const ReferenceContext& context) {
  std::vector<RunOutput> out(group.size());
  std::vector<CaseMapping> maps;
  bool any = false;
  for (std::size_t k = 0; k < group.size(); ++k) {
    maps.push_back(map_case(group[k]));
    for (const BodySpec& b : group[k].bodies) out[k].trajectory.body_names.push_back(b.name);
    if (!maps[k].available) {
      out[k].status = "unavailable";
      out[k].log = maps[k].reason;
    } else {
      out[k].warnings = maps[k].warnings;
      out[k].given = given_parameters(group[k]);
      any = true;
    }
  }
  if (!any) return out;
  const std::string program = yade_program();
  auto fail_all = [&](const std::string& status, const std::string& log) {
    for (std::size_t k = 0; k < group.size(); ++k)
      if (maps[k].available) {
        out[k].status = status;
        out[k].log = log;
        if (status == "unavailable") out[k].given.clear();  // never given to YADE
      }
    return out;
  };
  if (!executable(program)) return fail_all("unavailable", fmt::format("{} not found in PATH", program));
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(context.work_dir, ec);
  const std::string script = (fs::path(context.work_dir) / "script.py").string();
  const std::string log = (fs::path(context.work_dir) / "yade.log").string();
  const std::string output = (fs::path(context.work_dir) / "trajectories.bin").string();
  fs::remove(output, ec);
  try {
    write_file_atomically(script, make_script(group));
  } catch (const std::exception& e) {
    return fail_all("failed", e.what());
  }
  const ProcessResult r = run_process({program, "-j1", "-n", "-x", "script.py"}, context.work_dir, log,
                                      context.timeout_seconds);
  const std::string inputs = fmt::format("input {}, log {}", script, log);
  if (!r.started || r.timed_out || r.exit_code != 0)
    return fail_all("failed", describe_failure(r, "yade") + "; " + inputs);
  if (!fs::exists(output)) return fail_all("failed", fmt::format("yade wrote no {}; {}", output, inputs));
  const ParsedOutput parsed = parse_output(read_all(output), group);
  if (!parsed.error.empty()) return fail_all("failed", fmt::format("{}: {}; {}", output, parsed.error, inputs));
  std::size_t ran = 0;
  for (const CaseMapping& m : maps) ran += m.available ? 1 : 0;
  for (std::size_t k = 0; k < group.size(); ++k) {
    if (!maps[k].available) continue;
    out[k].wall_seconds = r.wall_seconds / static_cast<double>(ran);
    const std::size_t frames = parsed.trajectories[k].frames.size();
    if (frames != expected_frames(group[k])) {
      out[k].status = "failed";
      out[k].log = fmt::format("{}: case {} has {} frames, expected {}; {}", output, group[k].label, frames,
                               expected_frames(group[k]), inputs);
      continue;
    }
    out[k].trajectory = parsed.trajectories[k];
  }
  // The raw output (up to ~200 MB a sweep) is kept only when a case could not be read from it; the
  // script and the log always stay.
  if (std::all_of(out.begin(), out.end(), [](const RunOutput& o) { return o.status != "failed"; }))
    fs::remove(output, ec);
  return out;
}

std::string version() {
  const std::string program = yade_program();
  if (!executable(program)) return "yade (not found)";
  const std::string dir = (std::filesystem::temp_directory_path() / "demcheck-yade-version").string();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string log = dir + "/version.log";
  const ProcessResult r = run_process({program, "--version"}, dir, log, 60.0);
  if (!r.started) return "yade (not runnable)";
  std::istringstream lines(read_all(log));
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("Yade version:", 0) == 0) return "yade " + line.substr(14);
  return "yade (unknown version)";
}

}  // namespace

// What the scripts express (docs/references/yade.md); finer limits are checked per case by map_case.
Capabilities capabilities() {
  Capabilities c;
  c.features = {"kind:stack", "kind:cohesion", "kind:normal_impact", "kind:oblique_impact", "kind:sliding", "kind:rolling", "kind:spinning",
                "normal:hooke", "normal:hertz", "tangential:multistep", "coulomb_reset:spring", "no_tension",
                "shape:sphere", "shape:plate", "motion:free", "motion:fixed", "lock_rotation", "cohesion:constant",
                "coulomb_load:repulsive", "rolling_friction", "spinning_friction", "settle", "gravity_start"};
  c.reasons = {
      {"kind:settling", "the YADE adapter maps one plate and sets the Hertz law's rolling resistance contact by "
                        "contact from Python: a settling bed is not mapped"},
      {"normal:flores", "YADE has no Flores (hysteretic delta^(3/2)) normal law"},
      {"coulomb_load:net", "YADE's Hertz-Mindlin law with adhesion limits the shear force at tan(phi) (F_adhesion + "
                           "|F_n|) (after Thornton 1991): the repulsive load, not the net one"},
      {"tangential:onestep", "YADE's tangential laws always accumulate the displacement; no one-step mode"},
      {"coulomb_reset:spring_and_dashpot", "YADE's Coulomb clip rescales the elastic shear force only "
                                           "(coulomb_reset = spring)"},
      {"shape:box", "no box-plate contact law in YADE matches a box with per-corner Hertz contacts"},
      {"motion:prescribed", "prescribed motion is not mapped to YADE"},
      {"plates:many", "more than one plate is not mapped to YADE"},
      {"cohesion:dmt", "YADE has no DMT (C_2 sqrt R) cohesion law"},
      {"cohesion:perko", "YADE has no Perko cohesion law"},
      {"stop_when_settled", "the YADE adapter has no [stop] on kinetic energy"},
  };
  return c;
}

ReferenceCode reference_code() {
  ReferenceCode code;
  code.name = "yade";
  code.description = "YADE 2023.02a: Hertz-Mindlin, linear ViscElMat and CohFrict laws (soft contacts)";
  code.run_group = run_group;
  code.version = version;
  code.capabilities = capabilities();
  code.missing = [] {
    const std::string program = yade_program();
    return find_in_path(program).empty() ? program + " not found in PATH" : std::string();
  };
  // Scheduling hints (measured): ~1.3 s to start yade, ~11 us per case and step (engines + recorder).
  code.start_seconds = 1.3;
  // One process per scenario: each model's cases become scenes of their own law in one script,
  // which saves a 1.3 s start per model.
  code.one_group_per_scenario = true;
  code.case_step_seconds = 1.1e-5;
  return code;
}

}  // namespace demcheck::yade
