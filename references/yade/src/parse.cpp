// Reading trajectories.bin (record layout in driver.cpp) back into Trajectories.
#include <cstring>

#include <fmt/format.h>

#include "demcheck/yade/yade.h"

namespace demcheck::yade {

namespace {

constexpr std::size_t kHeader = 4;        // case index, time, n_bodies, n_contacts
constexpr std::size_t kPerBody = 15;
constexpr std::size_t kPerContact = 22;

Vec3 vec_at(const double* p) { return Vec3(p[0], p[1], p[2]); }

}  // namespace

int frame_every(const Case& c) { return std::max(kMinFrameEvery, c.record_every); }

std::size_t expected_frames(const Case& c) {
  const long steps = std::lround(c.duration / c.dt);
  const long every = frame_every(c);
  return static_cast<std::size_t>(steps / every + 1 + (steps % every != 0 ? 1 : 0));
}

ParsedOutput parse_output(const std::string& bytes, const std::vector<Case>& group) {
  ParsedOutput out;
  out.trajectories.resize(group.size());
  out.present.assign(group.size(), false);
  for (std::size_t k = 0; k < group.size(); ++k)
    for (const BodySpec& b : group[k].bodies) out.trajectories[k].body_names.push_back(b.name);
  if (bytes.size() % sizeof(double) != 0) {
    out.error = fmt::format("output is {} bytes, not a whole number of float64 values", bytes.size());
    return out;
  }
  std::vector<double> values(bytes.size() / sizeof(double));
  std::memcpy(values.data(), bytes.data(), bytes.size());  // x86-64: little-endian, as written
  std::size_t at = 0;
  while (at < values.size()) {
    if (values.size() - at < kHeader) {
      out.error = fmt::format("truncated record header at value {}", at);
      return out;
    }
    const double* h = values.data() + at;
    const long index = std::lround(h[0]);
    const std::size_t bodies = static_cast<std::size_t>(std::lround(h[2]));
    const std::size_t contacts = static_cast<std::size_t>(std::lround(h[3]));
    if (index < 0 || static_cast<std::size_t>(index) >= group.size() || bodies != group[index].bodies.size()) {
      out.error = fmt::format("record at value {} names case {} with {} bodies: not in this group", at, h[0], h[2]);
      return out;
    }
    const std::size_t size = kHeader + bodies * kPerBody + contacts * kPerContact;
    if (values.size() - at < size) {
      out.error = fmt::format("truncated record at value {}", at);
      return out;
    }
    Frame f;
    f.time = h[1];
    const double* p = h + kHeader;
    for (std::size_t b = 0; b < bodies; ++b, p += kPerBody)
      f.bodies.push_back({vec_at(p), vec_at(p + 3), vec_at(p + 6), vec_at(p + 9), vec_at(p + 12)});
    for (std::size_t s = 0; s < contacts; ++s, p += kPerContact) {
      ContactSample c;
      c.body_i = static_cast<int>(std::lround(p[0]));
      c.body_j = static_cast<int>(std::lround(p[1]));
      c.overlap = p[2];
      c.normal = vec_at(p + 3);
      c.normal_force = vec_at(p + 6);
      c.cohesion_force = vec_at(p + 9);
      c.tangential_force = vec_at(p + 12);
      c.rolling_torque = vec_at(p + 15);
      c.spinning_torque = vec_at(p + 18);
      c.sliding = p[21] != 0.0;
      f.contacts.push_back(c);
    }
    out.trajectories[index].frames.push_back(std::move(f));
    out.present[index] = true;
    at += size;
  }
  return out;
}

}  // namespace demcheck::yade
