// Running the benchmark deck through `lmp` (or `mpirun -np N lmp`) and reading log.lammps back: the
// thermo rows (kinetic energy, contacts per particle) and LAMMPS's own loop time.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "demcheck/core/file_io.h"
#include "demcheck/core/subprocess.h"
#include "demcheck/lammps/bench.h"
#include "demcheck/lammps/lammps.h"

namespace demcheck::lammps {

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) { return read_output_file(p.string()); }

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

[[noreturn]] void malformed(int line_number, const std::string& why) {
  throw std::runtime_error(fmt::format("log.lammps:{}: {}", line_number, why));
}

double to_double(const std::string& token, int line_number) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (token.empty() || *end != '\0') malformed(line_number, "not a number: \"" + token + "\"");
  return v;
}

long to_long(const std::string& token, int line_number) {
  char* end = nullptr;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (token.empty() || *end != '\0') malformed(line_number, "not an integer: \"" + token + "\"");
  return v;
}

// Column indices of the thermo header "Step Atoms c_translational c_rotational c_contacts".
struct ThermoColumns {
  std::size_t count = 0;
  std::size_t step = 0, atoms = 0, translational = 0, rotational = 0, contacts = 0;
};

// The header of the deck's thermo_style, or false for any other line.
bool thermo_header(const std::vector<std::string>& tokens, ThermoColumns& columns) {
  if (tokens.empty() || lower(tokens[0]) != "step") return false;
  auto find = [&](const char* name, std::size_t& index) {
    for (std::size_t k = 0; k < tokens.size(); ++k)
      if (lower(tokens[k]) == name) return index = k, true;
    return false;
  };
  columns.count = tokens.size();
  return find("step", columns.step) && find("atoms", columns.atoms) &&
         find("c_translational", columns.translational) && find("c_rotational", columns.rotational) &&
         find("c_contacts", columns.contacts);
}

// "Loop time of 1.234 on 2 procs for 200 steps with 8 atoms"
void loop_time(const std::vector<std::string>& t, int line_number, BenchRun& run) {
  if (t.size() < 12 || t[4] != "on" || t[6] != "procs" || t[7] != "for" || t[9] != "steps" || t[10] != "with")
    malformed(line_number, "unexpected Loop time line");
  run.loop_seconds = to_double(t[3], line_number);
  run.ranks = static_cast<int>(to_long(t[5], line_number));
  run.steps = to_long(t[8], line_number);
  run.atoms = to_long(t[11], line_number);
}

// The first line of `text` that reports an error, or "".
std::string first_error(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find("ERROR") != std::string::npos) return line;
  return "";
}

std::string error_in(const fs::path& p) {
  try {
    return first_error(read_text(p));
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

void parse_bench_log(const std::string& text, BenchRun& run) {
  std::istringstream in(text);
  ThermoColumns columns;
  bool in_thermo = false, header_seen = false, loop_seen = false;
  run.cpu_use_percent = 0.0;
  run.thermo_steps.clear();
  run.kinetic_energy.clear();
  run.contacts_per_particle.clear();
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::vector<std::string> tokens = split(line);
    if (starts_with(line, "Loop time of")) {
      if (!in_thermo) malformed(line_number, "Loop time without thermo rows before it");
      loop_time(tokens, line_number, run);
      in_thermo = false;
      loop_seen = true;
      continue;
    }
    // "95.3% CPU use with 2 MPI tasks x 1 OpenMP threads", after the Loop time line.
    if (loop_seen && tokens.size() > 3 && tokens[1] == "CPU" && tokens[2] == "use" && tokens[0].back() == '%') {
      run.cpu_use_percent = to_double(tokens[0].substr(0, tokens[0].size() - 1), line_number);
      continue;
    }
    if (!in_thermo) {
      if (!header_seen && thermo_header(tokens, columns)) in_thermo = header_seen = true;
      continue;
    }
    // Warnings (e.g. a neighbour list overflow) may interleave with the rows.
    if (tokens.empty() || starts_with(line, "WARNING")) continue;
    if (tokens.size() != columns.count)
      malformed(line_number, fmt::format("thermo row has {} columns, the header {}", tokens.size(), columns.count));
    run.thermo_steps.push_back(to_long(tokens[columns.step], line_number));
    to_long(tokens[columns.atoms], line_number);
    run.kinetic_energy.push_back(to_double(tokens[columns.translational], line_number) +
                                 to_double(tokens[columns.rotational], line_number));
    run.contacts_per_particle.push_back(to_double(tokens[columns.contacts], line_number));
  }
  if (!header_seen) throw std::runtime_error("log.lammps: no thermo header \"Step Atoms c_translational ...\"");
  if (!loop_seen) throw std::runtime_error(fmt::format("log.lammps:{}: ends before the \"Loop time of\" line", line_number));
  if (run.thermo_steps.empty()) throw std::runtime_error("log.lammps: no thermo rows");
}

BenchRun run_many_spheres(const ManySpheres& m, int ranks, const std::string& work_dir, double timeout_seconds) {
  BenchRun run;
  run.ranks = ranks;
  run.atoms = static_cast<long>(m.positions.size());
  run.steps = m.steps;
  auto finish = [&run](const std::string& status, const std::string& log) {
    run.status = status;
    run.log = log;
    return run;
  };
  if (ranks < 1) return finish("failed", fmt::format("ranks must be >= 1, not {}", ranks));
  const std::string program = lmp_program();
  if (find_in_path(program).empty()) return finish("unavailable", program + " not found in PATH");
  const std::string launcher = mpirun_program();
  if (ranks > 1 && find_in_path(launcher).empty()) return finish("unavailable", launcher + " not found in PATH");

  const fs::path dir = work_dir;
  const fs::path input = dir / "in.lammps", data = dir / "spheres.data";
  const fs::path lammps_log = dir / "log.lammps", screen = dir / "lmp.out";
  const std::string files =
      fmt::format("; input: {}; data: {}; LAMMPS log: {}", input.string(), data.string(), lammps_log.string());
  try {
    fs::create_directories(dir);
    write_file_atomically(input.string(), make_many_spheres_deck(m));
    write_file_atomically(data.string(), make_many_spheres_data(m));
  } catch (const std::exception& e) {
    return finish("failed", fmt::format("cannot write the deck {}: {}", input.string(), e.what()));
  }
  std::error_code ignored;
  fs::remove(lammps_log, ignored);  // never read a previous run's log

  const Launch launch = lmp_launch({"-in", "in.lammps", "-log", "log.lammps", "-screen", "none"}, ranks);
  const ProcessResult r = run_process(launch.argv, dir.string(), screen.string(), timeout_seconds, launch.environment);
  run.wall_seconds = r.wall_seconds;
  const std::string& what = launch.what;
  if (!r.started || r.timed_out || r.exit_code != 0) {
    std::string error = error_in(lammps_log);
    if (error.empty()) error = error_in(screen);
    return finish("failed", describe_failure(r, what) + (error.empty() ? "" : "; " + error) + files);
  }
  try {
    parse_bench_log(read_text(lammps_log), run);
  } catch (const std::exception& e) {
    return finish("failed", fmt::format("unreadable LAMMPS log: {}{}", e.what(), files));
  }
  if (run.ranks != ranks || run.steps != m.steps || run.atoms != static_cast<long>(m.positions.size()))
    return finish("failed", fmt::format("LAMMPS ran {} steps with {} atoms on {} procs, asked {} steps with {} atoms "
                                        "on {}{}",
                                        run.steps, run.atoms, run.ranks, m.steps, m.positions.size(), ranks, files));
  if (run.thermo_steps.back() != m.steps)
    return finish("failed", fmt::format("the last thermo row is step {}, not {}{}", run.thermo_steps.back(), m.steps,
                                        files));
  return finish("ok", files.substr(2));
}

}  // namespace demcheck::lammps
