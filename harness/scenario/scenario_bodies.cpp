// [materials.*] and [bodies.*] of a scenario file.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "demcheck/solver/cohesion_models.h"
#include "harness/scenario/scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

constexpr Bound kPoisson{-1.0, 0.5, true, true};       // nu in (-1, 0.5): E* and G* stay finite
constexpr Bound kImpactAngleDeg{0.0, 90.0, false, true};  // 90 deg would be a graze, tan = inf
// |n . t| below this (after normalising) counts as perpendicular.
constexpr double kPerpendicularTolerance = 1e-9;

constexpr std::array<std::string_view, 7> kMaterialKeys{
    "young", "poisson", "restitution", "friction", "rolling_friction", "spinning_friction", "cohesion"};

constexpr std::array<std::string_view, 14> kBodyKeys{
    "shape",    "material", "radius",   "mass",             "half_extents", "corner_radius",
    "position", "normal",   "velocity", "angular_velocity", "motion",       "impact", "lock_rotation", "rest_on"};
constexpr std::array<std::string_view, 7> kShapeKeys{"radius", "mass", "half_extents", "corner_radius",
                                                     "normal", "lock_rotation", "rest_on"};
constexpr std::array<std::string_view, 6> kImpactKeys{"normal_speed", "speed",   "angle_deg",
                                                     "normal",       "tangent", "partner"};
// Below this length a direction (the line of centres, a tangent made perpendicular) is degenerate.
constexpr double kDegenerateLength = 1e-9;

// The keys of a cohesion law's parameters (solver/cohesion_models.h), in the registry's order.
std::vector<std::string_view> cohesion_keys_of(const solver::CohesionModelEntry& law) {
  std::vector<std::string_view> keys;
  for (const solver::CohesionParameter& p : law.parameters) keys.push_back(p.key);
  return keys;
}

// Every law's parameter keys, each once: a key of another law is refused by name (refuse_keys).
std::vector<std::string_view> every_cohesion_parameter() {
  std::vector<std::string_view> keys;
  for (const solver::CohesionModelEntry& law : solver::kCohesionModels)
    for (const solver::CohesionParameter& p : law.parameters)
      if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) keys.push_back(p.key);
  return keys;
}

// The values a parameter may take (solver/sub_model.h) as the reader's bound.
Bound bound_of(solver::Domain domain) {
  switch (domain) {
    case solver::Domain::positive: return kPositive;
    case solver::Domain::non_negative: return kNonNegative;
    case solver::Domain::unit_interval: return kUnitInterval;
    case solver::Domain::poisson_ratio: return kPoisson;
  }
  return kAnyNumber;
}

std::vector<std::string_view> shape_keys_of(Shape shape) {
  switch (shape) {
    case Shape::sphere: return {"radius", "mass", "lock_rotation", "rest_on"};
    case Shape::box: return {"half_extents", "corner_radius", "mass", "lock_rotation"};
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
  const std::vector<std::string_view> parameters = every_cohesion_parameter();
  std::vector<std::string_view> allowed{"model"};
  allowed.insert(allowed.end(), parameters.begin(), parameters.end());
  s.allow_only(allowed);
  Cohesion c;
  c.model = s.keyword("model", kCohesionModelNames);
  const solver::CohesionModelEntry& law = solver::cohesion_model(c.model);
  refuse_keys(s, parameters, cohesion_keys_of(law), fmt::format("cohesion model \"{}\"", law.name));
  for (const solver::CohesionParameter& p : law.parameters) c.*p.field = s.number(p.key, bound_of(p.domain));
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

// An impact written with `speed`: its normal and tangent may come from the partner, so it is read once
// every body is known (resolve_impact).
struct PendingImpact {
  std::size_t body = 0;
  Section impact;
};

bool is_speed_form(const Section& s) { return s.has("speed"); }

// velocity = normal_speed * (n + tan(angle) t): the normal component is normal_speed whatever the angle.
Vec3 read_impact(const Section& s) {
  s.allow_only(kImpactKeys);
  if (s.has("partner"))
    s.fail("partner", "not used with normal_speed (normal and tangent are given); remove it, or give speed");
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

// The partner of an impact: the body named by `partner`, else the only other body of [bodies].
std::size_t impact_partner(const Section& s, const std::vector<BodySpec>& bodies, std::size_t self) {
  std::vector<std::string_view> others;
  for (std::size_t k = 0; k < bodies.size(); ++k)
    if (k != self) others.push_back(bodies[k].name);
  if (!s.has("partner")) {
    if (others.size() != 1)
      s.fail_missing("partner", fmt::format("the name of the body it hits (one of {}), or normal",
                                            others.empty() ? std::string("no other body") : join(others)));
    for (std::size_t k = 0; k < bodies.size(); ++k)
      if (k != self) return k;
  }
  const std::string name = s.string("partner");
  for (std::size_t k = 0; k < bodies.size(); ++k)
    if (k != self && bodies[k].name == name) return k;
  s.fail("partner", fmt::format("expected the name of another body (one of {}), got \"{}\"{}", join(others), name,
                                did_you_mean(name, others)));
}

// The direction of approach towards the partner: into a plate (-its normal), else along the line of
// centres from the body to the partner's centre.
Vec3 normal_towards(const Section& s, const BodySpec& body, const BodySpec& partner) {
  // 0 - n rather than -n: a zero component stays +0 (messages print [0, 0, -1], not [-0, -0, -1]).
  if (partner.shape == Shape::plate) return Vec3(Vec3::Zero() - partner.normal.normalized());
  const Vec3 line = partner.position - body.position;
  if (line.norm() < kDegenerateLength)
    s.fail("partner", fmt::format("expected a partner whose centre is apart from the body's, got \"{}\" at the same "
                                  "position {}", partner.name, format_vector(body.position)));
  return line.normalized();
}

// The tangent of an impact written with `speed`: `tangent` without its component along n, else the
// coordinate axis least aligned with n (x, then y, then z on a tie) made perpendicular to n.
Vec3 tangent_of(const Section& s, const Vec3& n) {
  Vec3 t;
  if (s.has("tangent")) {
    t = s.direction("tangent");
  } else {
    t = Vec3::UnitX();
    for (const Vec3& axis : {Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ())})
      if (std::abs(axis.dot(n)) < std::abs(t.dot(n))) t = axis;
  }
  const Vec3 perpendicular = t - t.dot(n) * n;
  if (perpendicular.norm() < kDegenerateLength)
    s.fail("tangent", fmt::format("expected a direction not parallel to the normal {}, got {}", format_vector(n),
                                  format_vector(t)));
  return perpendicular.normalized();
}

// velocity = speed (cos(angle) n + sin(angle) t): the speed is `speed` whatever the angle.
Vec3 resolve_impact(const Section& s, const std::vector<BodySpec>& bodies, std::size_t self) {
  s.allow_only(kImpactKeys);
  if (s.has("normal_speed"))
    s.fail("normal_speed", fmt::format("expected either speed (line {}) or normal_speed, not both",
                                       line_of(*s.find("speed"))));
  const double speed = s.number("speed", kPositive);
  const double angle_deg = s.number("angle_deg", kImpactAngleDeg);
  Vec3 n;
  if (s.has("normal")) {
    if (s.has("partner"))
      s.fail("partner", fmt::format("expected either normal (line {}) or partner, not both",
                                    line_of(*s.find("normal"))));
    n = s.direction("normal");
  } else {
    n = normal_towards(s, bodies[self], bodies[impact_partner(s, bodies, self)]);
  }
  const Vec3 t = tangent_of(s, n);
  const double angle = angle_deg * std::numbers::pi / 180.0;
  return speed * (std::cos(angle) * n + std::sin(angle) * t);
}

// Motion, velocities; an impact written with `speed` is left in `pending` for resolve_impact.
void read_motion(const Section& s, BodySpec& b, std::optional<Section>& pending) {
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
  b.velocity = s.vec3_or("velocity", Vec3::Zero());
  if (s.has("impact")) {
    const Section impact = s.section("impact");
    if (is_speed_form(impact)) pending = impact;
    else b.velocity = read_impact(impact);
  }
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

BodySpec read_body(const std::string& name, const Section& s, const std::map<std::string, Material>& materials,
                   std::optional<Section>& pending_impact) {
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
  // A body whose rotation is locked keeps its angular velocity: it translates only.
  b.lock_rotation = s.boolean_or("lock_rotation", false);
  read_motion(s, b, pending_impact);
  if (b.lock_rotation && !b.angular_velocity.isZero(0.0))
    s.fail("angular_velocity", fmt::format("expected zero for a body with lock_rotation = true (it never turns), got {}",
                                           format_vector(b.angular_velocity)));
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
  std::vector<PendingImpact> pending;
  for (const auto& [name, s] : all.subsections()) {
    std::optional<Section> impact;
    out.push_back(read_body(name, s, materials, impact));
    if (impact) pending.push_back({out.size() - 1, *impact});
  }
  // After every body: an impact's normal points at its partner, wherever that is in the file.
  for (const PendingImpact& p : pending) out[p.body].velocity = resolve_impact(p.impact, out, p.body);
  // rest_on names another body: a plate, or a sphere that never moves.
  for (const auto& [name, s] : all.subsections()) {
    if (!s.has("rest_on")) continue;
    BodySpec& body = *std::find_if(out.begin(), out.end(), [&](const BodySpec& b) { return b.name == name; });
    body.rest_on = s.string("rest_on");
    const auto partner = std::find_if(out.begin(), out.end(), [&](const BodySpec& b) { return b.name == body.rest_on; });
    if (partner == out.end() || partner->name == name ||
        !(partner->shape == Shape::plate || (partner->shape == Shape::sphere && partner->motion == Motion::fixed)))
      s.fail("rest_on", fmt::format("expected the name of a plate or of a fixed sphere other than '{}', got \"{}\"",
                                    name, body.rest_on));
    if (body.motion != Motion::free) s.fail("rest_on", "expected a free body: a body that never moves rests nowhere");
  }
  return out;
}

}  // namespace demcheck::scenario_detail
