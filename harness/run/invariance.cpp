#include "harness/run/invariance.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <utility>

#include <Eigen/Geometry>

namespace demcheck::invariance {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The cyclic permutation applied to a vector: (x, y, z) -> (z, x, y), so that x -> y -> z -> x. No
// arithmetic: the permuted scene is the same numbers, which a matrix product would also give (its
// entries are 0 and 1) but this says plainly.
Vec3 permuted(const Vec3& v) { return Vec3(v.z(), v.x(), v.y()); }

// Every vector of the scene mapped by `map`: positions, velocities, angular velocities (a proper
// rotation maps the pseudo-vector like a vector), plate normals, the gravity.
template <class Map>
void rotate_scene(Case& c, Map map) {
  for (BodySpec& b : c.bodies) {
    b.position = map(b.position);
    b.velocity = map(b.velocity);
    b.angular_velocity = map(b.angular_velocity);
    b.normal = map(b.normal);
  }
  c.gravity = map(c.gravity);
}

}  // namespace

const char* to_string(Transform t) {
  switch (t) {
    case Transform::swap: return "swap";
    case Transform::permutation: return "permutation";
    case Transform::rotation: return "rotation";
    case Transform::boost: return "boost";
  }
  return "?";
}

std::string reference_of(Transform t) { return std::string("invariance/") + to_string(t); }

Mat3 permutation_matrix() {
  Mat3 r = Mat3::Zero();
  r(1, 0) = r(2, 1) = r(0, 2) = 1.0;  // columns: the images of e_x, e_y, e_z
  return r;
}

Mat3 rotation_matrix() {
  return Eigen::AngleAxisd(kRotationDegrees * kPi / 180.0, kRotationAxis.normalized()).toRotationMatrix();
}

namespace {

// The first body of `shape` in `c`, or none.
const BodySpec* first_of_shape(const Case& c, Shape shape) {
  for (const BodySpec& b : c.bodies)
    if (b.shape == shape) return &b;
  return nullptr;
}

}  // namespace

Transformed transform_case(const Case& c, Transform t) {
  Transformed out{c, ""};
  Case& m = out.c;
  // The case as it is, with the reason it cannot be transformed.
  auto unavailable = [&c](std::string reason) { return Transformed{c, std::move(reason)}; };
  switch (t) {
    case Transform::swap:
      std::reverse(m.bodies.begin(), m.bodies.end());
      break;
    case Transform::permutation:
      rotate_scene(m, permuted);
      for (BodySpec& b : m.bodies) b.half_extents = permuted(b.half_extents);
      break;
    case Transform::rotation: {
      if (const BodySpec* box = first_of_shape(c, Shape::box))
        return unavailable(fmt::format("body '{}' is a box, and a box has no orientation in a scenario (its faces "
                                       "lie along the axes): only the axis permutation can turn it",
                                       box->name));
      const Mat3 r = rotation_matrix();
      rotate_scene(m, [&r](const Vec3& v) { return Vec3(r * v); });
      break;
    }
    case Transform::boost:
      if (const BodySpec* plate = first_of_shape(c, Shape::plate))
        return unavailable(fmt::format("body '{}' is a plate, which cannot move: a boost holds where no plate is "
                                       "involved",
                                       plate->name));
      if (c.settle_time > 0.0)
        return unavailable("the settle phase holds the free bodies at rest in the unboosted frame (run.settle_time): "
                           "a boosted copy cannot say at rest in the moving frame");
      for (BodySpec& b : m.bodies) {
        if (b.motion == Motion::fixed) b.motion = Motion::prescribed;
        b.velocity += kBoost;
      }
      break;
  }
  return out;
}

TransformedScenarios transform_scenarios(const std::vector<Scenario>& scenarios, Transform t) {
  TransformedScenarios out;
  out.transform = t;
  for (const Scenario& s : scenarios) {
    Scenario copy = s;
    copy.cases.clear();
    // Nothing of a transformed run is drawn or compared between codes: only its observables count.
    copy.report.keep_trajectories = CaseChoice{};
    copy.report.compare_trajectories = CaseChoice{};
    std::vector<std::size_t> index;
    std::vector<std::pair<std::size_t, std::string>> unavailable;
    for (std::size_t k = 0; k < s.cases.size(); ++k) {
      if (!holds_invariance(s.cases[k])) continue;
      Transformed tc = transform_case(s.cases[k], t);
      if (!tc.unavailable.empty()) {
        unavailable.emplace_back(k, std::move(tc.unavailable));
        continue;
      }
      copy.cases.push_back(std::move(tc.c));
      index.push_back(k);
    }
    out.scenarios.push_back(std::move(copy));
    out.index.push_back(std::move(index));
    out.unavailable.push_back(std::move(unavailable));
  }
  return out;
}

std::vector<InvarianceRun> run_invariance(const std::vector<Scenario>& scenarios, const MatrixOptions& options) {
  std::vector<InvarianceRun> runs;
  runs.reserve(std::size(kTransforms));
  for (Transform t : kTransforms) {
    InvarianceRun& run = runs.emplace_back();
    run.cases = transform_scenarios(scenarios, t);
    MatrixOptions o = options;
    o.work_dir = (std::filesystem::path(options.work_dir) / (std::string("invariance-") + to_string(t))).string();
    o.progress = nullptr;
    const auto start = std::chrono::steady_clock::now();
    run.matrix = run_matrix(run.cases.scenarios, o);
    run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << fmt::format("invariance: {} in {:.1f} s\n", to_string(t), run.wall_seconds);
  }
  return runs;
}

}  // namespace demcheck::invariance
