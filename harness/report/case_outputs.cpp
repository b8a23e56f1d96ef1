// Per-case outputs of `demcheck run`: the trajectory as CSV and the observables as JSON.
#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "demcheck/core/file_io.h"
#include "harness/report/case_outputs.h"
#include "harness/run/run_cases.h"

namespace demcheck {

namespace {

std::string folder_name(const Case& c) { return file_slug(std::string(to_string(c.model)) + "_" + c.label); }

std::string vec(const Vec3& v, int digits) {
  return fmt::format("{:.{}g},{:.{}g},{:.{}g}", v.x(), digits, v.y(), digits, v.z(), digits);
}

}  // namespace

std::string file_slug(const std::string& text) {
  std::string slug = text;
  for (char& ch : slug)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_')) ch = '_';
  return slug;
}

// One row per (frame, body): t, body, position, velocity, angular velocity, force, torque.
std::string bodies_csv(const Trajectory& t, int digits) {
  std::string out = "t,body,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz\n";
  for (const Frame& f : t.frames)
    for (std::size_t b = 0; b < f.bodies.size(); ++b) {
      const BodySample& s = f.bodies[b];
      out += fmt::format("{:.17g},{},{},{},{},{},{}\n", f.time, t.body_names[b], vec(s.position, digits),
                         vec(s.velocity, digits), vec(s.angular_velocity, digits), vec(s.force, digits),
                         vec(s.torque, digits));
    }
  return out;
}

// One row per (frame, contact point): overlap, normal, forces on j, torques on i, sliding flag.
std::string contacts_csv(const Trajectory& t, int digits) {
  std::string out =
      "t,body_i,body_j,point,overlap,nx,ny,nz,fn_x,fn_y,fn_z,fc_x,fc_y,fc_z,ft_x,ft_y,ft_z,"
      "mr_x,mr_y,mr_z,mt_x,mt_y,mt_z,sliding\n";
  for (const Frame& f : t.frames)
    for (const ContactSample& s : f.contacts)
      out += fmt::format("{:.17g},{},{},{},{:.{}g},{},{},{},{},{},{},{}\n", f.time, t.body_names[s.body_i],
                         t.body_names[s.body_j], s.point, s.overlap, digits, vec(s.normal, digits),
                         vec(s.normal_force, digits), vec(s.cohesion_force, digits), vec(s.tangential_force, digits),
                         vec(s.rolling_torque, digits), vec(s.spinning_torque, digits), s.sliding ? 1 : 0);
  return out;
}

void write_case_outputs(const CaseResult& result, const std::string& dir) {
  const Case& c = *result.source;
  const std::filesystem::path folder = std::filesystem::path(dir) / folder_name(c);
  std::filesystem::create_directories(folder);
  write_file_atomically((folder / "trajectory.csv").string(), bodies_csv(result.run.trajectory));
  write_file_atomically((folder / "contacts.csv").string(), contacts_csv(result.run.trajectory));
  nlohmann::json j;
  j["test"] = c.test;
  j["case"] = c.label;
  j["model"] = to_string(c.model);
  j["code"] = "solver";
  j["status"] = result.run.status;
  j["warnings"] = result.run.warnings;
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [metric, value] : result.observables.values)
    values[metric] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  j["observables"] = values;
  j["notes"] = result.observables.notes;
  write_file_atomically((folder / "observables.json").string(), j.dump(2) + "\n");
}

}  // namespace demcheck
