// The report's data: run.json and the thinned trajectories (layout in docs/report-data.md).
#include "harness/report/report_data.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcheck/core/file_io.h"
#include "demcheck/core/subprocess.h"
#include "harness/scenario/data_dir.h"
#include "harness/kinds/kinds.h"
#include "harness/report/case_outputs.h"
#include "harness/run/run_cases.h"
#include "harness/observe/observables_util.h"

namespace demcheck {

namespace {

constexpr double kGitTimeoutSeconds = 10.0;

// The git checkout demcheck runs from: the data folder (data_dir.h) when it is the top of one (a
// source tree, not an install); "" otherwise.
std::string source_checkout() {
  try {
    const std::filesystem::path dir = data_dir();
    std::error_code ec;
    return std::filesystem::exists(dir / ".git", ec) ? dir.string() : "";
  } catch (const DataDirError&) {
    return "";
  }
}

// Runs `git -C <source checkout> ARGS` and returns its output, or "" when there is no checkout or
// git fails.
std::string git_output(const std::vector<std::string>& args) {
  const std::string checkout = source_checkout();
  if (checkout.empty()) return "";
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / fmt::format("demcheck-git-{}", static_cast<long>(getpid()));
  std::filesystem::create_directories(scratch);
  std::vector<std::string> argv{"git", "-C", checkout};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::string log = (scratch / "git.log").string();
  const ProcessResult r = run_process(argv, scratch.string(), log, kGitTimeoutSeconds);
  std::string text;
  if (r.started && r.exit_code == 0) {
    std::ifstream in(log);
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  std::error_code ignored;
  std::filesystem::remove_all(scratch, ignored);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

// Every k-th frame so that at most kReportMaxFrames remain; the first and the last always.
Trajectory thinned(const Trajectory& t) {
  Trajectory out;
  out.body_names = t.body_names;
  const std::size_t n = t.frames.size();
  if (n <= kReportMaxFrames) {
    out.frames = t.frames;
    return out;
  }
  const std::size_t stride = (n - 1 + kReportMaxFrames - 2) / (kReportMaxFrames - 1);
  for (std::size_t k = 0; k < n; k += stride) out.frames.push_back(t.frames[k]);
  if ((n - 1) % stride != 0) out.frames.push_back(t.frames.back());
  return out;
}

}  // namespace

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string source_commit() {
  const std::string sha = git_output({"rev-parse", "HEAD"});
  if (sha.empty()) return "unknown";
  const std::string changes = git_output({"status", "--porcelain", "--untracked-files=no"});
  return changes.empty() ? sha : sha + "-dirty";
}

RunInfo collect_run_info(const std::string& kind, const std::string& started_at, double wall_seconds,
                         const std::vector<std::vector<CodeResults>>& matrix, bool with_recorded) {
  RunInfo info;
  info.kind = kind;
  info.started_at = started_at;
  info.commit = source_commit();
  info.host = host_name();
  info.wall_seconds = wall_seconds;
  if (!matrix.empty())
    for (std::size_t k = 0; k < matrix.front().size(); ++k) {
      const CodeResults& first = matrix.front()[k];
      CodeInfo c{first.code, first.variant, first.version, first.description, first.missing, 0.0};
      for (const auto& scenario : matrix) c.wall_seconds += scenario[k].wall_seconds;
      if (c.code == "solver" && c.version.empty()) c.version = "demcheck " + info.commit;
      info.codes.push_back(c);
    }
  if (with_recorded)
    info.codes.push_back({"chrono-recorded", "", "recorded output (references/chrono/data/README.md)",
                          "Chrono's recorded runs on these tests, read from files: recorded, never live", "", 0.0});
  return info;
}

void write_run_json(const RunInfo& info, const std::vector<Row>& rows, const std::string& dir) {
  nlohmann::json j = to_json(info);
  nlohmann::json counts = nlohmann::json::object();
  for (const Row& r : rows) {
    nlohmann::json& slot = counts[code_label(r.code, r.variant)][r.status];
    slot = slot.is_null() ? 1 : slot.get<int>() + 1;
  }
  j["counts"] = counts;
  std::filesystem::create_directories(dir);
  write_file_atomically((std::filesystem::path(dir) / "run.json").string(), j.dump(2) + "\n");
}

void write_report_data(const std::vector<Scenario>& scenarios, const std::vector<std::vector<CodeResults>>& matrix,
                       const std::string& dir) {
  const std::filesystem::path root(dir);
  nlohmann::json index = nlohmann::json::array();
  for (std::size_t si = 0; si < scenarios.size() && si < matrix.size(); ++si) {
    const Scenario& s = scenarios[si];
    for (const CodeResults& code : matrix[si])
      for (std::size_t k = 0; k < code.results.size() && k < s.cases.size(); ++k) {
        const Case& c = s.cases[k];
        const CaseResult& r = code.results[k];
        if (!kinds::keeps_trajectory(s, c) || r.run.status != "ok" || r.run.trajectory.frames.empty()) continue;
        const std::string folder = fmt::format("data/{}/{}", file_slug(s.test), file_slug(code_label(code.code, code.variant)));
        const std::string stem = file_slug(std::string(to_string(c.model)) + "_" + c.label);
        const std::string bodies = folder + "/" + stem + ".csv";
        const std::string contacts = folder + "/" + stem + "_contacts.csv";
        std::filesystem::create_directories(root / folder);
        const Trajectory t = thinned(r.run.trajectory);
        write_file_atomically((root / bodies).string(), bodies_csv(t, kReportDigits));
        write_file_atomically((root / contacts).string(), contacts_csv(t, kReportDigits));
        const int plate = obs::plate_body(c);
        nlohmann::json normal = nullptr;
        if (plate >= 0) {
          const Vec3 n = c.bodies[plate].normal.normalized();
          normal = {n.x(), n.y(), n.z()};
        }
        index.push_back({{"test", s.test}, {"case", c.label}, {"model", to_string(c.model)}, {"code", code.code},
                         {"variant", code.variant}, {"bodies", bodies}, {"contacts", contacts},
                         {"moving_body", c.bodies[obs::moving_body(c)].name}, {"plate_normal", normal}});
      }
  }
  std::filesystem::create_directories(root / "data");
  write_file_atomically((root / "data" / "index.json").string(),
                        nlohmann::json{{"trajectories", index}}.dump(1) + "\n");
  write_plot_specs(scenarios, dir);
}

void write_plot_specs(const std::vector<Scenario>& scenarios, const std::string& dir) {
  nlohmann::json tests = nlohmann::json::array();
  std::vector<std::string> seen;
  for (const Scenario& s : scenarios) {
    const kinds::Kind* kind = kinds::find(s.kind.name);
    if (kind == nullptr || kind->pictures == nullptr) continue;
    if (std::find(seen.begin(), seen.end(), s.test) != seen.end()) continue;  // one test, one set of pictures
    seen.push_back(s.test);
    tests.push_back({{"test", s.test}, {"kind", kind->name}, {"pictures", kind->pictures(s.test)}});
  }
  const std::filesystem::path data = std::filesystem::path(dir) / "data";
  std::filesystem::create_directories(data);
  write_file_atomically((data / "plots.json").string(), nlohmann::json{{"tests", tests}}.dump(1) + "\n");
}

}  // namespace demcheck
