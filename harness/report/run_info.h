// What a run was: when, on which commit and host, with which versions of the codes, how long each
// code took. Written beside results.json as run.json, stored with the rows in the history database,
// and shown at the top of every report. Plain data; no physics.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcheck {

struct CodeInfo {
  std::string code;          // "solver", "lammps", "yade", "bullet", "chrono-recorded"
  std::string variant;       // "" or e.g. "naive"
  std::string version;       // e.g. "LAMMPS 29 Sep 2021 - Update 2"; "" when not known
  std::string description;   // one line: what this code is (e.g. "the rigid-body limit: ...")
  std::string missing;       // "" when installed, else why its rows are unavailable
  double wall_seconds = 0.0; // summed over its processes
};

struct RunInfo {
  std::string kind;          // "verify" | "nightly"
  std::string started_at;    // ISO 8601 UTC, e.g. "2026-12-13T19:15:19Z"
  std::string commit;        // git commit of the source tree ("unknown" outside a checkout)
  std::string host;          // host name
  double wall_seconds = 0.0; // the whole run
  std::vector<CodeInfo> codes;
};

inline nlohmann::json to_json(const CodeInfo& c) {
  return {{"code", c.code},       {"variant", c.variant}, {"version", c.version},
          {"description", c.description}, {"missing", c.missing}, {"wall_seconds", c.wall_seconds}};
}

inline nlohmann::json to_json(const RunInfo& r) {
  nlohmann::json codes = nlohmann::json::array();
  for (const CodeInfo& c : r.codes) codes.push_back(to_json(c));
  return {{"kind", r.kind}, {"started_at", r.started_at}, {"commit", r.commit},
          {"host", r.host}, {"wall_seconds", r.wall_seconds}, {"codes", codes}};
}

// The inverse of to_json; missing keys read as empty / 0. Throws nlohmann::json::exception on a
// value of the wrong type.
inline RunInfo run_info_from_json(const nlohmann::json& j) {
  RunInfo r;
  r.kind = j.value("kind", "");
  r.started_at = j.value("started_at", "");
  r.commit = j.value("commit", "");
  r.host = j.value("host", "");
  r.wall_seconds = j.value("wall_seconds", 0.0);
  if (j.contains("codes"))
    for (const nlohmann::json& c : j.at("codes")) {
      CodeInfo info;
      info.code = c.value("code", "");
      info.variant = c.value("variant", "");
      info.version = c.value("version", "");
      info.description = c.value("description", "");
      info.missing = c.value("missing", "");
      info.wall_seconds = c.value("wall_seconds", 0.0);
      r.codes.push_back(info);
    }
  return r;
}

}  // namespace demcheck
