// [materials.*] and [bodies.*] of a scenario file.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

constexpr Bound kPoisson{-1.0, 0.5, true, true};       // nu in (-1, 0.5): E* and G* stay finite
constexpr Bound kImpactAngleDeg{0.0, 90.0, false, true};  // 90 deg would be a graze, tan = inf
// |n . t| below this (after normalising) counts as perpendicular.
constexpr double kPerpendicularTolerance = 1e-9;

constexpr std::array<std::string_view, 7> kMaterialKeys{
    "young", "poisson", "restitution", "friction", "rolling_friction", "spinning_friction", "cohesion"};

constexpr std::array<std::string_view, 6> kCohesionKeys{
    "model", "force", "coefficient", "hamaker", "cleanliness", "separation"};
constexpr std::array<std::string_view, 5> kCohesionParameters{
    "force", "coefficient", "hamaker", "cleanliness", "separation"};

constexpr std::array<std::string_view, 12> kBodyKeys{
    "shape",    "material", "radius",   "mass",             "half_extents", "corner_radius",
    "position", "normal",   "velocity", "angular_velocity", "motion",       "impact"};
constexpr std::array<std::string_view, 5> kShapeKeys{"radius", "mass", "half_extents", "corner_radius",
                                                     "normal"};
constexpr std::array<std::string_view, 4> kImpactKeys{"normal_speed", "angle_deg", "normal", "tangent"};

std::vector<std::string_view> cohesion_keys_of(CohesionModel model) {
  switch (model) {
    case CohesionModel::none: return {};
    case CohesionModel::constant: return {"force"};
    case CohesionModel::dmt: return {"coefficient"};
    case CohesionModel::perko: return {"hamaker", "cleanliness", "separation"};
  }
  return {};
}

std::vector<std::string_view> shape_keys_of(Shape shape) {
  switch (shape) {
    case Shape::sphere: return {"radius", "mass"};
    case Shape::box: return {"half_extents", "corner_radius", "mass"};
    case Shape::plate: return {"normal"};
  }
  return {};
}

// A key that belongs to another variant (radius on a plate, hamaker on a constant cohesion) would be
// silently ignored; refuse it so the file says what is simulated.
void refuse_keys(const Section& s, std::span<const std::string_view> candidates,
                 const std::vector<std::string_view>& used, std::string_view what) {
  for (const Entry& e : in_file_order(s.table())) {
    const bool candidate = std::find(candidates.begin(), candidates.end(), e.key) != candidates.end();
    const bool is_used = std::find(used.begin(), used.end(), e.key) != used.end();
    if (candidate && !is_used) {
      s.reader().fail(e.line, s.key(e.key),
                      fmt::format("not used by {} (it takes {}); remove it", what,
                                  used.empty() ? std::string("no parameters") : join(used)));
    }
  }
}

Cohesion read_cohesion(const Section& s) {
  s.allow_only(kCohesionKeys);
  Cohesion c;
  c.model = s.keyword("model", kCohesionModelNames);
  refuse_keys(s, kCohesionParameters, cohesion_keys_of(c.model),
              fmt::format("cohesion model \"{}\"", name_of(kCohesionModelNames, c.model)));
  switch (c.model) {
    case CohesionModel::none: break;
    case CohesionModel::constant: c.constant_force = s.number("force", kNonNegative); break;
    case CohesionModel::dmt: c.dmt_coefficient = s.number("coefficient", kNonNegative); break;
    case CohesionModel::perko:
      c.hamaker = s.number("hamaker", kPositive);
      c.cleanliness = s.number("cleanliness", kUnitInterval);
      c.separation = s.number("separation", kPositive);
      break;
  }
  return c;
}

Material read_material(const std::string& name, const Section& s) {
  s.allow_only(kMaterialKeys);
  Material m;
  m.name = name;
  m.young = s.number("young", kPositive);
  m.poisson = s.number("poisson", kPoisson);
  m.restitution = s.number("restitution", kUnitInterval);
  m.friction = s.number_or("friction", kNonNegative, 0.0);
  m.rolling_friction = s.number_or("rolling_friction", kNonNegative, 0.0);
  m.spinning_friction = s.number_or("spinning_friction", kNonNegative, 0.0);
  if (const auto cohesion = s.section_if("cohesion")) m.cohesion = read_cohesion(*cohesion);
  return m;
}

// velocity = normal_speed * (n + tan(angle) t): the normal component is normal_speed whatever the angle.
Vec3 read_impact(const Section& s) {
  s.allow_only(kImpactKeys);
  const double normal_speed = s.number("normal_speed", kPositive);
  const double angle_deg = s.number("angle_deg", kImpactAngleDeg);
  const Vec3 n = s.direction("normal");
  const Vec3 t = s.direction("tangent");
  if (std::abs(n.dot(t)) >= kPerpendicularTolerance) {
    s.fail("tangent", fmt::format("expected a direction perpendicular to {} (|n.t| < 1e-9 after "
                                  "normalising), got n.t = {}",
                                  s.key("normal"), format_number(n.dot(t))));
  }
  const double angle = angle_deg * std::numbers::pi / 180.0;
  return normal_speed * (n + std::tan(angle) * t);
}

void read_motion(const Section& s, BodySpec& b) {
  if (b.shape == Shape::plate) {
    b.motion = s.keyword_or("motion", kMotionNames, Motion::fixed);
    if (b.motion != Motion::fixed) {
      s.fail("motion", fmt::format("expected \"fixed\" for a plate (plates never move), got {}",
                                   describe(*s.find("motion"))));
    }
  } else {
    b.motion = s.keyword_or("motion", kMotionNames, Motion::free);
  }

  if (s.has("impact") && s.has("velocity")) {
    s.fail("impact", fmt::format("expected either velocity (line {}) or impact, not both",
                                 line_of(*s.find("velocity"))));
  }
  if (b.motion == Motion::fixed && s.has("impact")) {
    s.fail("impact", "expected no impact for a fixed body (it never moves)");
  }
  b.velocity = s.has("impact") ? read_impact(s.section("impact")) : s.vec3_or("velocity", Vec3::Zero());
  b.angular_velocity = s.vec3_or("angular_velocity", Vec3::Zero());
  // A fixed body never moves: a velocity given to it would be silently dropped.
  const auto require_zero = [&](std::string_view key, const Vec3& v) {
    if (b.motion == Motion::fixed && !v.isZero(0.0)) {
      s.fail(key, fmt::format("expected zero for a fixed body (it never moves), got {}; use "
                              "motion = \"prescribed\" to move it at a constant velocity",
                              format_vector(v)));
    }
  };
  require_zero("velocity", b.velocity);
  require_zero("angular_velocity", b.angular_velocity);
}

BodySpec read_body(const std::string& name, const Section& s,
                   const std::map<std::string, Material>& materials) {
  s.allow_only(kBodyKeys);
  BodySpec b;
  b.name = name;
  b.shape = s.keyword("shape", kShapeNames);
  refuse_keys(s, kShapeKeys, shape_keys_of(b.shape), fmt::format("a {}", name_of(kShapeNames, b.shape)));

  b.material = read_material_name(s, materials);

  switch (b.shape) {
    case Shape::sphere:
      b.radius = s.number("radius", kPositive);
      b.mass = s.number("mass", kPositive);
      break;
    case Shape::box:
      b.half_extents = s.vec3("half_extents", kPositive);
      b.corner_radius = s.number_or("corner_radius", kPositive, b.corner_radius);
      b.mass = s.number("mass", kPositive);
      break;
    case Shape::plate:
      b.normal = s.direction("normal");
      break;
  }
  b.position = s.vec3("position");
  read_motion(s, b);
  return b;
}

}  // namespace

std::string read_material_name(const Section& s, const std::map<std::string, Material>& materials) {
  const std::string name = s.string("material");
  if (materials.count(name) == 0) {
    std::vector<std::string_view> names;
    for (const auto& [material_name, material] : materials) names.push_back(material_name);
    s.fail("material", fmt::format("expected the name of a [materials.NAME] table (one of {}), got \"{}\"{}",
                                   join(names), name, did_you_mean(name, names)));
  }
  return name;
}

std::map<std::string, Material> read_materials(const Section& root) {
  const Section all = root.section("materials");
  if (all.table().empty()) {
    root.reader().fail(all.line(), "materials", "expected at least one [materials.NAME] table");
  }
  std::map<std::string, Material> out;
  for (const auto& [name, s] : all.subsections()) out[name] = read_material(name, s);
  return out;
}

std::vector<BodySpec> read_bodies(const Section& root, const std::map<std::string, Material>& materials) {
  const Section all = root.section("bodies");
  if (all.table().empty()) {
    root.reader().fail(all.line(), "bodies", "expected at least one [bodies.NAME] table");
  }
  std::vector<BodySpec> out;
  for (const auto& [name, s] : all.subsections()) out.push_back(read_body(name, s, materials));
  return out;
}

}  // namespace demcheck::scenario_detail
