// The LAMMPS reference: write the deck of a group, run `lmp` once, read the dumps back.
#include "demcheck/lammps/lammps.h"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "demcheck/core/file_io.h"
#include "demcheck/core/subprocess.h"
#include "layout.h"

namespace demcheck::lammps {

namespace {

namespace fs = std::filesystem;

constexpr double kVersionTimeout = 30.0;  // [s] `lmp -h`

std::string read_text(const fs::path& p) { return read_output_file(p.string()); }

bool same_run_settings(const Case& a, const Case& b) {
  return a.dt == b.dt && a.duration == b.duration && a.settle_time == b.settle_time &&
         a.gravity_start == b.gravity_start && a.record_every == b.record_every;
}

// What the output shows of LAMMPS's own differences from our model (docs/references/lammps.md).
std::vector<std::string> case_warnings(const Case& c, Mapping mapping) {
  std::vector<std::string> w;
  double restitution = 1.0;
  for (const auto& [name, m] : c.materials) restitution = std::min(restitution, m.restitution);
  if (c.coulomb_reset == CoulombReset::spring && restitution < 1.0)
    w.push_back("LAMMPS resets the tangential spring so that spring plus dashpot give the Coulomb force "
                "(CoulombReset::spring_and_dashpot), not the spring alone as this case asks");
  if (mapping == Mapping::naive && c.model == NormalModel::hertz)
    w.push_back("naive mapping: damping tsuji with e itself, hertz/material wall (E* = E/(2(1-nu))), mindlin NULL");
  return w;
}

std::vector<RunOutput> run_group(const std::vector<Case>& group, const ReferenceContext& context, Mapping mapping) {
  std::vector<RunOutput> out(group.size());
  std::vector<Case> runnable;
  std::vector<std::size_t> runnable_index;
  for (std::size_t k = 0; k < group.size(); ++k) {
    const std::string reason = unavailable_reason(group[k]);
    if (!reason.empty()) {
      out[k].status = "unavailable";
      out[k].log = reason;
    } else {
      runnable.push_back(group[k]);
      runnable_index.push_back(k);
    }
  }
  if (runnable.empty()) return out;
  auto fail_all = [&](const std::string& why) {
    for (std::size_t k : runnable_index) {
      out[k].status = "failed";
      out[k].log = why;
    }
    return out;
  };
  const std::string program = lmp_program();
  const std::string launcher = context.mpi_ranks > 1 ? mpirun_program() : program;
  for (const std::string& needed : {program, launcher})
    if (find_in_path(needed).empty()) {
      for (std::size_t k : runnable_index) {
        out[k].status = "unavailable";
        out[k].log = needed + " not found in PATH";
      }
      return out;
    }
  for (const Case& c : runnable)
    if (!same_run_settings(c, runnable.front()))
      return fail_all("the cases of one group differ in dt, duration, settle_time, gravity_start or record_every");
  // What the deck below gives LAMMPS, whatever becomes of the run.
  for (std::size_t n = 0; n < runnable.size(); ++n) out[runnable_index[n]].given = given_parameters(runnable[n], mapping);

  const fs::path dir = context.work_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path input = dir / "in.lammps";
  const fs::path lammps_log = dir / "log.lammps";
  const fs::path screen = dir / "lmp.out";
  std::string deck;
  try {
    deck = make_deck(runnable, mapping);
    write_file_atomically(input.string(), deck);
  } catch (const std::exception& e) {
    return fail_all(fmt::format("cannot write the deck {}: {}", input.string(), e.what()));
  }
  const Launch launch = lmp_launch({"-in", "in.lammps", "-log", "log.lammps", "-screen", "none"}, context.mpi_ranks);
  const ProcessResult r =
      run_process(launch.argv, dir.string(), screen.string(), context.timeout_seconds, launch.environment);
  const std::string files = fmt::format("; input: {}; LAMMPS log: {}", input.string(), lammps_log.string());
  if (!r.started || r.timed_out || r.exit_code != 0) return fail_all(describe_failure(r, launch.what) + files);

  const detail::Layout layout = detail::make_layout(runnable, mapping);
  const std::vector<std::size_t> block = detail::block_of_cases(layout, runnable.size());
  std::vector<std::vector<DumpFrame>> frames(layout.blocks.size());
  try {
    for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
      frames[b] = parse_atom_dump(read_text(dir / fmt::format("atoms_{}.dump", b)));
      if (layout.blocks[b].has_pairs) parse_pair_dump(read_text(dir / fmt::format("pairs_{}.dump", b)), frames[b]);
      if (frames[b].size() < 2) throw std::runtime_error(fmt::format("atoms_{}.dump has fewer than 2 frames", b));
    }
  } catch (const std::exception& e) {
    return fail_all(fmt::format("unreadable LAMMPS output in {}: {}{}", dir.string(), e.what(), files));
  }
  const double share = r.wall_seconds / static_cast<double>(runnable.size());
  for (std::size_t n = 0; n < runnable.size(); ++n) {
    RunOutput& o = out[runnable_index[n]];
    try {
      o.trajectory = detail::to_trajectory(runnable, n, layout, frames[block[n]]);
      o.status = "ok";
      o.log = files.substr(2);
      o.warnings = case_warnings(runnable[n], mapping);
      const detail::Block& bl = layout.blocks[block[n]];
      if (const int every = detail::frame_every(bl, runnable); every != runnable[n].record_every)
        o.warnings.push_back(fmt::format("LAMMPS frames every {} steps, not every {} (the per-step text dump cost "
                                         "3 s a sweep); the sliding flag still covers every step (fix ave/atom)",
                                         every, runnable[n].record_every));
    } catch (const std::exception& e) {
      o.status = "failed";
      o.log = fmt::format("cannot read case {} from the dumps in {}: {}{}", runnable[n].label, dir.string(), e.what(),
                          files);
    }
    o.wall_seconds = share;
  }
  // The dumps (up to ~100 MB a sweep) are kept only when a case could not be read from them; the
  // deck and the logs always stay.
  if (std::all_of(out.begin(), out.end(), [](const RunOutput& o) { return o.status != "failed"; }))
    for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
      std::error_code ignored;
      fs::remove(dir / fmt::format("atoms_{}.dump", b), ignored);
      fs::remove(dir / fmt::format("pairs_{}.dump", b), ignored);
    }
  return out;
}

// The deck without its header line (which names the mapping), and what the output would say
// besides the trajectories: every case's unavailable reason and warnings.
std::string input_key(const std::vector<Case>& group, Mapping mapping) {
  std::vector<Case> runnable;
  std::string key;
  for (const Case& c : group) {
    const std::string reason = unavailable_reason(c);
    key += "# case " + c.label + ": " + (reason.empty() ? "runs" : reason) + "\n";
    for (const std::string& w : case_warnings(c, mapping)) key += "# warning: " + w + "\n";
    if (reason.empty()) runnable.push_back(c);
  }
  if (runnable.empty()) return "";  // nothing would run
  const std::string deck = make_deck(runnable, mapping);
  const auto header_end = deck.find('\n');
  return key + (header_end == std::string::npos ? deck : deck.substr(header_end + 1));
}

std::string version() {
  const std::string program = lmp_program();
  if (find_in_path(program).empty()) return program + " not found in PATH";
  const fs::path dir = fs::temp_directory_path() / fmt::format("demcheck-lmp-version-{}", ::getpid());
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path log = dir / "help.txt";
  const ProcessResult r = run_process({program, "-h"}, dir.string(), log.string(), kVersionTimeout);
  std::string line, found = "unknown LAMMPS version";
  std::ifstream in(log);
  while (std::getline(in, line))
    if (line.find("Large-scale Atomic/Molecular") != std::string::npos) {
      const auto dash = line.find(" - ");
      found = "LAMMPS " + (dash == std::string::npos ? line : line.substr(dash + 3));
      break;
    }
  fs::remove_all(dir, ec);
  return r.started ? found : program + " could not be started";
}

}  // namespace

std::string lmp_program() {
  const char* env = std::getenv("DEMCHECK_LMP");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string("lmp");
}

std::string mpirun_program() {
  const char* env = std::getenv("DEMCHECK_MPIRUN");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string("mpirun");
}

Launch lmp_launch(const std::vector<std::string>& arguments, int ranks) {
  Launch l;
  const std::string program = lmp_program();
  l.argv.push_back(program);
  l.argv.insert(l.argv.end(), arguments.begin(), arguments.end());
  l.environment = {"OMP_NUM_THREADS=1"};
  l.what = program;
  if (ranks > 1) {
    const std::string launcher = mpirun_program();
    l.argv.insert(l.argv.begin(), {launcher, "-np", std::to_string(ranks)});
    l.environment.push_back("OMPI_ALLOW_RUN_AS_ROOT=1");
    l.environment.push_back("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1");
    if (static_cast<unsigned>(ranks) > std::thread::hardware_concurrency())
      l.environment.push_back("OMPI_MCA_rmaps_base_oversubscribe=1");
    l.what = fmt::format("{} -np {} {}", launcher, ranks, program);
  }
  return l;
}

// What the decks express (pair_style granular, fix wall/gran granular; docs/references/lammps.md).
// Finer limits (one plate facing +z outside a settling bed, no torques between two spheres) are
// checked per case by unavailable_reason.
Capabilities capabilities() {
  Capabilities c;
  c.features = {"kind:stack", "kind:cohesion", "kind:normal_impact", "kind:oblique_impact", "kind:sliding", "kind:rolling", "kind:spinning", "kind:settling",
                "normal:hooke", "normal:hertz", "tangential:multistep", "coulomb_reset:spring",
                "coulomb_reset:spring_and_dashpot", "no_tension", "lock_rotation", "shape:sphere", "shape:plate", "motion:free",
                "motion:fixed", "plates:many", "rolling_friction", "spinning_friction", "settle", "gravity_start",
                "stop_when_settled"};
  c.reasons = {
      {"normal:flores", "LAMMPS 29Sep2021 pair granular has no Flores hysteretic damping (damping: velocity, "
                        "mass_velocity, viscoelastic, tsuji)"},
      {"tangential:onestep", "one-step tangential history (Chrono's OneStep) has no counterpart in LAMMPS "
                             "(linear_nohistory is a dashpot only)"},
      {"cohesion:constant", "LAMMPS has no constant cohesion force (its dmt/jkr cohesion grows with the radius and "
                            "is tied to the normal law)"},
      {"cohesion:perko", "LAMMPS has no Perko (van der Waals) cohesion"},
      {"cohesion:dmt", "LAMMPS dmt pull-off is 2 pi gamma R (linear in R), ours C_2 sqrt(R): not mapped"},
      {"shape:box", "LAMMPS granular has no box particle (spheres only)"},
      {"motion:prescribed", "prescribed motion is not mapped by this adapter"},
  };
  return c;
}

ReferenceCode reference_code(Mapping mapping) {
  ReferenceCode code;
  code.name = "lammps";
  code.description = mapping == Mapping::workaround
                         ? "LAMMPS pair/wall granular, mapped with explicit wall stiffnesses and an e-honouring Tsuji "
                           "coefficient"
                         : "LAMMPS pair/wall granular as a user trusting its defaults writes it";
  code.run_group = [mapping](const std::vector<Case>& group, const ReferenceContext& context) {
    return run_group(group, context, mapping);
  };
  code.version = [] { return version(); };
  code.capabilities = capabilities();
  code.missing = [] {
    const std::string program = lmp_program();
    return find_in_path(program).empty() ? program + " not found in PATH" : std::string();
  };
  if (mapping == Mapping::naive) code.variant = "naive";
  code.input_key = [mapping](const std::vector<Case>& group) { return input_key(group, mapping); };
  // Scheduling hints (measured): ~0.3 s to start lmp, ~2 us per case and step with text dumps.
  code.start_seconds = 0.3;
  code.case_step_seconds = 2e-6;
  return code;
}

std::vector<ReferenceCode> reference_codes() {
  return {reference_code(Mapping::workaround), reference_code(Mapping::naive)};
}

}  // namespace demcheck::lammps
