// `demcheck bench`: one deck (bench_deck.h) through the solver's many-body path and through LAMMPS
// in the same run: particle-steps per second, contacts per particle, the kinetic energy history of
// both (the same physics, or the speed does not count), the ratios, the 1 -> 2 core speed-ups, and
// optionally the cost per particle-step at 1k, 10k and 100k spheres.
#include <fmt/format.h>

#include <malloc.h>

#include <algorithm>
#include <barrier>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "harness/cli/bench_deck.h"
#include "harness/cli/commands.h"
#include "demcheck/core/file_io.h"

namespace demcheck {

namespace {

// Same physics (stated, not tuned): contacts per particle within 2% of LAMMPS's at every thermo row,
// and the kinetic energy within 5% of the run's peak kinetic energy at every row. The peak, not the
// row's own value: the lattice's kinetic energy decays towards zero, where a relative difference
// says nothing. What differs is the rolling model: LAMMPS's `rolling sds` is a spring-dashpot with a
// Coulomb-type limit, ours a constant torque with a no-reversal guard (physics.md sec. 5); with mu_r = 0 the
// two codes agree to 1e-4 (`--rolling-friction 0`), with mu_r = 0.09 to ~2% of the peak.
constexpr double kContactTolerance = 0.02;
constexpr double kEnergyTolerance = 0.05;

struct Measured {
  std::string code;
  int threads = 1;
  long particles = 0, steps = 0;
  double contacts_per_particle = 0.0;  // at the end
  double particle_steps_per_s = 0.0;
  double seconds = 0.0;
  double memory_bytes_per_particle = 0.0;
  std::vector<long> thermo_steps;
  std::vector<double> kinetic_energy, contacts;
  std::string status = "ok", log;
};

// Bytes allocated by this process and not freed (glibc's count: small blocks plus mmapped ones).
double allocated_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

// `ready`, if given, runs once the system is built and before the clock starts (the two runs at
// once wait there for each other, so that their timed windows overlap).
Measured run_solver_bench(const lammps::ManySpheres& deck, int threads, int lanes,
                          const std::function<void()>& ready = {}) {
  Measured m;
  m.code = "solver";
  m.threads = threads;
  m.particles = static_cast<long>(deck.positions.size());
  m.steps = deck.steps;
  const double memory_before = allocated_bytes();
  solver::ParticleSystem system(bench::solver_bodies(deck), bench::solver_settings(deck), {threads, 0.0, lanes});
  system.keep_contact_details(false);  // the benchmark reads no contact records
  auto sample = [&](long step) {
    m.thermo_steps.push_back(step);
    m.kinetic_energy.push_back(system.kinetic_energy());
    m.contacts.push_back(2.0 * static_cast<double>(system.sphere_contacts()) / static_cast<double>(m.particles));
  };
  system.compute_forces();
  sample(0);
  if (ready) ready();
  double seconds = 0.0;
  for (long n = 0; n < deck.steps;) {  // a thermo row every thermo_every steps and at the end
    const long batch = std::min<long>(deck.thermo_every, deck.steps - n);
    const auto start = std::chrono::steady_clock::now();
    system.advance(batch);  // integrate, then the forces at the new positions, batch times
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    n += batch;
    sample(n);
  }
  m.seconds = seconds;
  // the system's own memory at its largest (the list and the slots are sized at the last rebuild)
  m.memory_bytes_per_particle = (allocated_bytes() - memory_before) / static_cast<double>(m.particles);
  m.particle_steps_per_s = static_cast<double>(m.particles) * static_cast<double>(m.steps) / seconds;
  m.contacts_per_particle = m.contacts.back();
  return m;
}

Measured run_lammps_bench(const lammps::ManySpheres& deck, int ranks, const std::string& work_dir) {
  Measured m;
  m.code = "lammps";
  m.threads = ranks;
  m.particles = static_cast<long>(deck.positions.size());
  m.steps = deck.steps;
  const lammps::BenchRun r = lammps::run_many_spheres(deck, ranks, work_dir, 3600.0);
  m.status = r.status;
  m.log = r.log;
  if (r.status != "ok") return m;
  m.seconds = r.loop_seconds;
  m.particle_steps_per_s = static_cast<double>(r.atoms) * static_cast<double>(r.steps) / r.loop_seconds;
  m.thermo_steps = r.thermo_steps;
  m.kinetic_energy = r.kinetic_energy;
  m.contacts = r.contacts_per_particle;
  m.contacts_per_particle = r.contacts_per_particle.empty() ? 0.0 : r.contacts_per_particle.back();
  if (r.cpu_use_percent > 0.0 && r.cpu_use_percent < 90.0)
    m.log = fmt::format("LAMMPS reports {:.1f}% CPU use: its ranks shared cores with other work", r.cpu_use_percent);
  return m;
}

std::string rate(double per_s) { return fmt::format("{:.3e}", per_s); }

void print_row(const Measured& m) {
  if (m.status != "ok") {
    std::cout << fmt::format("{:<8} {:>7}  {}: {}\n", m.code, m.threads, m.status, m.log);
    return;
  }
  std::cout << fmt::format("{:<8} {:>7} {:>10} {:>7} {:>18.3f} {:>18} {:>10.1f}{}\n", m.code, m.threads, m.particles,
                           m.steps, m.contacts_per_particle, rate(m.particle_steps_per_s),
                           1e9 / m.particle_steps_per_s, m.log.empty() ? "" : "  (" + m.log + ")");
}

// The same physics: contact counts and kinetic energy row by row (printed, and judged).
bool same_physics(const Measured& solver, const Measured& lammps) {
  double peak = 0.0;
  for (double e : solver.kinetic_energy) peak = std::max(peak, std::abs(e));
  for (double e : lammps.kinetic_energy) peak = std::max(peak, std::abs(e));
  std::cout << "\nsame physics? (contacts within " << kContactTolerance * 100 << "%, kinetic energy within "
            << kEnergyTolerance * 100 << "% of its peak, " << fmt::format("{:.6e}", peak) << " J)\n";
  std::cout << fmt::format("{:>8} {:>14} {:>14} {:>12} {:>14} {:>14} {:>10} {:>10}\n", "step", "contacts solver",
                           "contacts lmp", "rel diff", "KE solver [J]", "KE lmp [J]", "/ peak", "/ own");
  bool same = solver.thermo_steps == lammps.thermo_steps;
  if (!same) std::cout << "  the thermo rows differ in step\n";
  const std::size_t rows = std::min(solver.thermo_steps.size(), lammps.thermo_steps.size());
  for (std::size_t k = 0; k < rows; ++k) {
    const double dc = std::abs(solver.contacts[k] - lammps.contacts[k]) / std::max(lammps.contacts[k], 1e-300);
    const double difference = std::abs(solver.kinetic_energy[k] - lammps.kinetic_energy[k]);
    const double de = peak > 0.0 ? difference / peak : 0.0;
    const double own = std::max(std::abs(solver.kinetic_energy[k]), std::abs(lammps.kinetic_energy[k]));
    const bool ok = dc <= kContactTolerance && de <= kEnergyTolerance;
    same = same && ok;
    std::cout << fmt::format("{:>8} {:>14.4f} {:>14.4f} {:>12.2e} {:>14.6e} {:>14.6e} {:>10.2e} {:>10.2e}{}\n",
                             solver.thermo_steps[k], solver.contacts[k], lammps.contacts[k], dc,
                             solver.kinetic_energy[k], lammps.kinetic_energy[k], de,
                             own > 0.0 ? difference / own : 0.0, ok ? "" : "  <- differs");
  }
  std::cout << (same ? "  yes\n" : "  NO: the speed comparison does not count\n");
  return same;
}

nlohmann::json to_json(const Measured& m) {
  return {{"code", m.code},
          {"threads", m.threads},
          {"particles", m.particles},
          {"steps", m.steps},
          {"contacts_per_particle", m.contacts_per_particle},
          {"particle_steps_per_s", m.particle_steps_per_s},
          {"seconds", m.seconds},
          {"status", m.status},
          {"log", m.log},
          {"thermo_steps", m.thermo_steps},
          {"kinetic_energy", m.kinetic_energy},
          {"contacts", m.contacts}};
}

}  // namespace

int bench_command(const BenchOptions& options) {
  namespace fs = std::filesystem;
  lammps::ManySpheres deck = bench::glass_bead_lattice(options.particles, options.steps, options.thermo_every);
  deck.material.rolling_friction = options.rolling_friction;
  std::cout << fmt::format(
      "deck: {} glass beads (d = 1 mm, rho = 2500, E = 70 MPa, nu = 0.24, e = 0.97, mu = 0.16, mu_r = {}), "
      "Hertz with Mindlin history and rolling friction, dt = 1 us, gravity; a simple cubic lattice at 0.999 d "
      "in a box of six walls; {} steps; each figure the fastest of {} runs; solver sphere pairs {} at once\n\n",
      deck.positions.size(), deck.material.rolling_friction, deck.steps, options.repeat,
      options.lanes == 0 ? solver::available_lanes().front() : options.lanes);
  std::cout << fmt::format("{:<8} {:>7} {:>10} {:>7} {:>18} {:>18} {:>10}\n", "code", "threads", "particles", "steps",
                           "contacts/particle", "particle-steps/s", "ns/p-step");
  // Each figure is the fastest of `repeat` runs: on a shared machine the slowest runs measure the
  // neighbours. The rounds interleave the codes (solver 1, 2 threads, LAMMPS 1, 2 ranks, then again),
  // so that a slow spell of the machine does not fall on one code only. Every repeat must give the
  // same physics (the solver: the same bits).
  auto keep_faster = [](Measured& best, Measured again) {
    if (best.status != "ok") return;
    if (again.status != "ok") {
      best = again;
      return;
    }
    if (again.code == "solver" && again.kinetic_energy != best.kinetic_energy) {
      best.status = "failed";
      best.log = "a repeat of the same deck gave other bits";
      return;
    }
    if (again.seconds < best.seconds) best = again;
  };
  auto fastest = [&](auto&& run_once) {
    Measured best = run_once();
    for (int k = 1; k < options.repeat && best.status == "ok"; ++k) keep_faster(best, run_once());
    return best;
  };
  std::vector<Measured> all;
  auto lammps_dir = [&](int t) { return (fs::path(options.work_dir) / fmt::format("lammps-np{}", t)).string(); };
  // The machine's own ceiling for a 2-core speed-up: two independent 1-thread runs of the deck at
  // once (no shared data, no synchronisation). Where they reach less than 2x one run's throughput
  // together, the cores share something (a physical core's two hyperthreads, caches, memory). It runs
  // in each round right after the solver's own runs, so that it measures the machine as they found it.
  const bool has_one = std::find(options.threads.begin(), options.threads.end(), 1) != options.threads.end();
  const bool has_two = std::find(options.threads.begin(), options.threads.end(), 2) != options.threads.end();
  Measured both;
  both.status = "unavailable";
  auto two_runs_at_once = [&] {
    Measured a, b;
    std::barrier start(2);  // both built: the timed windows begin together
    auto ready = [&] { start.arrive_and_wait(); };
    std::thread other([&] { b = run_solver_bench(deck, 1, options.lanes, ready); });
    a = run_solver_bench(deck, 1, options.lanes, ready);
    other.join();
    if (both.status == "ok" && a.particle_steps_per_s + b.particle_steps_per_s <= both.particle_steps_per_s) return;
    both = a;
    both.code = "solver_two_runs_at_once";
    both.threads = 2;
    both.particle_steps_per_s = a.particle_steps_per_s + b.particle_steps_per_s;
    both.log = "two independent 1-thread runs side by side: their summed throughput";
  };
  for (int round = 0; round < options.repeat; ++round) {
    std::size_t at = 0;
    auto take = [&](Measured m) {
      if (round == 0) all.push_back(std::move(m));
      else keep_faster(all[at], std::move(m));
      ++at;
    };
    for (int t : options.threads) take(run_solver_bench(deck, t, options.lanes));
    if (has_one && has_two) two_runs_at_once();
    if (options.lammps)
      for (int t : options.threads) take(run_lammps_bench(deck, t, lammps_dir(t)));
  }
  for (const Measured& m : all) print_row(m);
  auto find = [&](const std::string& code, int threads) -> const Measured* {
    for (const Measured& m : all)
      if (m.code == code && m.threads == threads && m.status == "ok") return &m;
    return nullptr;
  };
  bool ok = true;
  std::cout << "\n";
  for (int t : options.threads) {
    const Measured* s = find("solver", t);
    const Measured* l = find("lammps", t);
    if (s && l)
      std::cout << fmt::format("solver / LAMMPS on {} core(s): {:.2f}x\n", t, s->particle_steps_per_s / l->particle_steps_per_s);
  }
  for (const char* code : {"solver", "lammps"}) {
    const Measured* one = find(code, 1);
    for (int t : options.threads)
      if (const Measured* m = find(code, t); one && m && t > 1)
        std::cout << fmt::format("{} speed-up 1 -> {} cores: {:.2f}x\n", code, t, m->particle_steps_per_s / one->particle_steps_per_s);
  }
  if (const Measured* one = find("solver", 1))
    for (int t : options.threads)
      if (const Measured* m = find("solver", t); m && t > 1) {
        const bool identical = m->kinetic_energy == one->kinetic_energy && m->contacts == one->contacts;
        std::cout << fmt::format("solver with {} threads: kinetic energy and contacts {} those of 1 thread\n", t,
                                 identical ? "bit-identical to" : "DIFFER from");
        ok = ok && identical;
      }
  if (const Measured* one = find("solver", 1); one && both.status == "ok") {
    all.push_back(both);
    const double ceiling = both.particle_steps_per_s / one->particle_steps_per_s;
    std::cout << fmt::format("machine: two independent 1-thread solver runs at once reach {:.2f}x one run's "
                             "throughput (the ceiling of a 2-core speed-up on this machine)\n",
                             ceiling);
    if (const Measured* two = find("solver", 2))
      std::cout << fmt::format("solver speed-up 1 -> 2 cores as a share of that ceiling: {:.0f}%\n",
                               100.0 * two->particle_steps_per_s / both.particle_steps_per_s);
  }
  if (const Measured* s = find("solver", 1); s && find("lammps", 1)) ok = same_physics(*s, *find("lammps", 1)) && ok;
  for (const Measured& m : all) ok = ok && (m.status == "ok" || m.status == "unavailable");

  if (options.scaling) {
    std::cout << "\nscaling (solver, 1 thread" << (options.lammps ? "; LAMMPS, 1 rank" : "") << "): cost per particle-step\n";
    std::cout << fmt::format("{:<8} {:>10} {:>7} {:>12} {:>22}\n", "code", "particles", "steps", "ns/p-step",
                             "memory/particle");
    for (long n : {1000L, 10000L, 100000L}) {
      const long steps = std::clamp(20000000L / n, 200L, 20000L);
      const lammps::ManySpheres d = bench::glass_bead_lattice(n, steps, static_cast<int>(steps));
      Measured s = fastest([&] { return run_solver_bench(d, 1, options.lanes); });
      all.push_back(s);
      std::cout << fmt::format("{:<8} {:>10} {:>7} {:>12.1f} {:>20.0f} B\n", "solver", n, steps,
                               1e9 / s.particle_steps_per_s, s.memory_bytes_per_particle);
      if (options.lammps) {
        const std::string dir = (fs::path(options.work_dir) / fmt::format("lammps-scaling-{}", n)).string();
        Measured l = fastest([&] { return run_lammps_bench(d, 1, dir); });
        all.push_back(l);
        if (l.status == "ok")
          std::cout << fmt::format("{:<8} {:>10} {:>7} {:>12.1f}\n", "lammps", n, steps, 1e9 / l.particle_steps_per_s);
        else
          std::cout << fmt::format("{:<8} {:>10} {:>7}  {}: {}\n", "lammps", n, steps, l.status, l.log);
      }
    }
  }
  if (!options.json_path.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const Measured& m : all) rows.push_back(to_json(m));
    write_file_atomically(options.json_path, rows.dump(1) + "\n");
  }
  return ok ? 0 : kExitFail;
}

}  // namespace demcheck
