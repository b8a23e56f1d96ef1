// From a Case to its YADE counterpart (law, per-body materials, per-pair values), or the reason why
// YADE has none. Every number YADE receives is computed here, so the script's driver only copies.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "demcheck/yade/yade.h"

namespace demcheck::yade {

namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
// YADE's CohFrict and Mindlin moments are elastic-plastic: the rotational springs get
// 2 k_t r_i r_j, YADE's own default (CohFrictMat alphaKr = alphaKtw = 2).
constexpr double kRotationalStiffnessFactor = 2.0;
// Relative tolerance for "these pairs have the same stiffness" (they share one YADE material).
constexpr double kSameValue = 1e-12;
// The smallest en YADE's Hertz-Mindlin damping honours (see map_case).
constexpr double kSmallestRestitution = 1e-6;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// physics.md sec. 1: effective values of a pair; a plate (or a fixed body) has infinite radius / mass.
struct Pair {
  int a = 0, b = 0;           // body indices, a < b; the plate, if any, is `plate`
  int plate = -1;
  double radius = 0.0;        // R
  double mass = 0.0;          // M
  double modulus = 0.0;       // E*
  double restitution = 0.0, friction = 0.0, rolling = 0.0, spinning = 0.0;
  double weight = 0.0;        // m g along the plate normal (plate pairs), for static overlaps
  double sphere_radius = 0.0; // the sphere's radius (plate pairs), min of both otherwise
};

double inverse_sum(double x, double y) {  // (1/x + 1/y)^-1 with 1/inf = 0
  const double sx = std::isinf(x) ? 0.0 : 1.0 / x, sy = std::isinf(y) ? 0.0 : 1.0 / y;
  return 1.0 / (sx + sy);
}

std::vector<Pair> pairs_of(const Case& c) {
  std::vector<Pair> out;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < c.bodies.size(); ++a)
    for (std::size_t b = a + 1; b < c.bodies.size(); ++b) {
      const BodySpec &A = c.bodies[a], &B = c.bodies[b];
      if (A.shape == Shape::plate && B.shape == Shape::plate) continue;
      if (A.motion != Motion::free && B.motion != Motion::free) continue;
      const Material &ma = c.materials.at(A.material), &mb = c.materials.at(B.material);
      Pair p;
      p.a = static_cast<int>(a);
      p.b = static_cast<int>(b);
      p.plate = A.shape == Shape::plate ? p.a : (B.shape == Shape::plate ? p.b : -1);
      auto r = [&](const BodySpec& s) { return s.shape == Shape::plate ? inf : s.radius; };
      auto m = [&](const BodySpec& s) { return s.motion == Motion::free ? s.mass : inf; };
      p.radius = inverse_sum(r(A), r(B));
      p.mass = inverse_sum(m(A), m(B));
      p.modulus = 1.0 / ((1 - ma.poisson * ma.poisson) / ma.young + (1 - mb.poisson * mb.poisson) / mb.young);
      p.restitution = std::min(ma.restitution, mb.restitution);
      p.friction = std::min(ma.friction, mb.friction);
      p.rolling = std::min(ma.rolling_friction, mb.rolling_friction);
      p.spinning = std::min(ma.spinning_friction, mb.spinning_friction);
      p.sphere_radius = std::min(r(A), r(B));
      if (p.plate >= 0) {
        const BodySpec& plate = c.bodies[p.plate];
        const BodySpec& sphere = p.plate == p.a ? B : A;
        p.weight = std::max(0.0, -sphere.mass * c.gravity.dot(plate.normal.normalized()));
      }
      out.push_back(p);
    }
  return out;
}

// physics.md eq. (14), Hooke: k_n = 16/15 E* sqrt(R) (15 M v_c^2 / (16 E* sqrt(R)))^(1/5).
double hooke_stiffness(const Pair& p, double v_c) {
  const double a = p.modulus * std::sqrt(p.radius);
  return 16.0 / 15.0 * a * std::pow(15.0 * p.mass * v_c * v_c / (16.0 * a), 0.2);
}

// physics.md eq. (15), Hooke: g_n = sqrt(4 M k_n / (1 + (pi / ln e)^2)); e = 0 is critical, e = 1 undamped.
double hooke_damping(const Pair& p, double k_n) {
  if (p.restitution >= 1.0) return 0.0;
  if (p.restitution <= 0.0) return std::sqrt(4.0 * p.mass * k_n);
  const double ratio = kPi / std::log(p.restitution);
  return std::sqrt(4.0 * p.mass * k_n / (1.0 + ratio * ratio));
}

// physics.md eq. (29), Hertz-Mindlin: k_t = 8 G* sqrt(R delta), G* of two equal materials E / (4 (2-nu)(1+nu)).
double mindlin_shear_stiffness(const Pair& p, const Material& m, double overlap) {
  const double g_star = 1.0 / (2.0 * 2.0 * (2.0 - m.poisson) * (1.0 + m.poisson) / m.young);
  return 8.0 * g_star * std::sqrt(p.radius * overlap);
}

std::optional<std::string> common_unavailable(const Case& c) {
  if (c.model == NormalModel::flores) return "YADE has no Flores (hysteretic delta^(3/2)) normal law";
  if (c.tangential == TangentialMode::onestep)
    return "YADE's tangential laws always accumulate the displacement; no one-step mode";
  if (c.coulomb_reset == CoulombReset::spring_and_dashpot)
    return "YADE's Coulomb clip rescales the elastic shear force only (coulomb_reset = spring)";
  int plates = 0;
  for (const BodySpec& b : c.bodies) {
    if (b.shape == Shape::box)
      return "no box-plate contact law in YADE matches a box with per-corner Hertz contacts (test 5)";
    if (b.motion == Motion::prescribed) return "prescribed motion is not mapped to YADE";
    if (b.shape == Shape::plate) ++plates;
  }
  if (plates > 1) return "more than one plate is not mapped to YADE";
  for (const auto& [name, m] : c.materials) {
    if (m.cohesion.model == CohesionModel::dmt || m.cohesion.model == CohesionModel::perko)
      return fmt::format("YADE has no {} cohesion law", m.cohesion.model == CohesionModel::dmt ? "DMT (C_2 sqrt R)" : "Perko");
    if (m.cohesion.model == CohesionModel::constant && m.cohesion.constant_force > 0.0 && c.model == NormalModel::hooke)
      return "YADE's linear viscoelastic law (ViscElMat) has no constant cohesion";
  }
  return std::nullopt;
}

bool axis_aligned(const Vec3& n) {
  const Vec3 u = n.normalized().cwiseAbs();
  return u.maxCoeff() > 1.0 - 1e-12;
}

json body_json(const BodySpec& b) {
  json j{{"name", b.name}, {"shape", b.shape == Shape::plate ? "plate" : "sphere"},
         {"fixed", b.motion == Motion::fixed}, {"position", vec(b.position)}, {"velocity", vec(b.velocity)},
         {"angular_velocity", vec(b.angular_velocity)}, {"lock_rotation", b.lock_rotation}};
  if (b.shape == Shape::plate) j["normal"] = vec(b.normal.normalized());
  else {
    j["radius"] = b.radius;
    j["mass"] = b.mass;
  }
  return j;
}

}  // namespace

CaseMapping map_case(const Case& c) {
  CaseMapping out;
  if (auto why = common_unavailable(c)) {
    out.reason = *why;
    return out;
  }
  const std::vector<Pair> pairs = pairs_of(c);
  const bool rolling = std::any_of(pairs.begin(), pairs.end(), [](const Pair& p) { return p.rolling > 0.0; });
  const bool spinning = std::any_of(pairs.begin(), pairs.end(), [](const Pair& p) { return p.spinning > 0.0; });
  double constant_cohesion = 0.0;
  for (const Pair& p : pairs) {
    const Material &ma = c.materials.at(c.bodies[p.a].material), &mb = c.materials.at(c.bodies[p.b].material);
    auto force = [](const Material& m) { return m.cohesion.model == CohesionModel::constant ? m.cohesion.constant_force : 0.0; };
    constant_cohesion = std::max(constant_cohesion, std::min(force(ma), force(mb)));
  }
  if (c.model == NormalModel::hertz) {
    if (spinning) {
      out.reason = "YADE's Hertz-Mindlin twisting moment is elastic without a Coulomb-type limit, and CohFrict "
                   "(which limits it) has a linear normal law: no Hertz law with spinning friction";
      return out;
    }
    out.law = "mindlin";
  } else {
    out.law = (rolling || spinning) ? "cohfrict" : "viscel";
  }
  if (out.law == "cohfrict" && constant_cohesion > 0.0) {
    out.reason = "CohFrict's cohesion is a bond strength, not a constant force while in contact";
    return out;
  }
  int plate = -1;
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (c.bodies[k].shape == Shape::plate) plate = static_cast<int>(k);
  if (plate >= 0 && out.law != "cohfrict" && !axis_aligned(c.bodies[plate].normal)) {
    out.reason = "a YADE wall is axis-aligned; this plate's normal is not";
    return out;
  }

  json materials = json::array();
  json pair_list = json::array();
  for (const BodySpec& b : c.bodies) {
    const Material& m = c.materials.at(b.material);
    materials.push_back({{"friction", m.friction}, {"young", m.young}, {"poisson", m.poisson}});
  }
  double gamma = 0.0;
  bool uses_en = false;

  if (out.law == "mindlin") {
    for (const Pair& p : pairs) {
      json j{{"a", p.a}, {"b", p.b}, {"plate_index", p.plate}};
      // e = 0 makes YADE's en path NaN (log 0). physics.md sec. 2.5's limit e -> 0 uses ln(eps), but YADE's Mindlin
      // damping breaks down below en ~ 1e-7 (measured at dt = 1e-5: en = 1e-7 gives e' = 0.41, en = eps
      // blows up), and betan = 1 ("critical" at every overlap) gives e' = 0.12. Measured honoured down
      // to en = 1e-6 (e' = 9.2e-7): that is the floor.
      j["en"] = std::max(p.restitution, kSmallestRestitution);
      uses_en = true;
      if (rolling) {
        // Static overlap under the weight (or 1e-3 R without gravity) fixes the rolling spring.
        const double overlap = p.weight > 0.0 ? std::pow(p.weight / (4.0 / 3.0 * p.modulus * std::sqrt(p.radius)), 2.0 / 3.0)
                                              : 1e-3 * p.radius;
        const double k_t = mindlin_shear_stiffness(p, c.materials.at(c.bodies[p.a].material), overlap);
        j["rolling_stiffness"] = kRotationalStiffnessFactor * k_t * p.sphere_radius * p.sphere_radius;
        j["rolling_limit"] = p.rolling * p.sphere_radius;  // M_r = mu_r r |F_n| (physics.md sec. 5)
      }
      if (constant_cohesion > 0.0) {
        // DMT adhesion of Hertz-Mindlin: F = 4 pi R gamma, constant while in contact. One gamma per scene.
        const double g = constant_cohesion / (4.0 * kPi * p.radius);
        if (gamma > 0.0 && std::abs(g - gamma) > kSameValue * gamma) {
          out.reason = "constant cohesion with pairs of different R needs a gamma per pair; YADE has one";
          return out;
        }
        gamma = g;
      }
      pair_list.push_back(j);
    }
  } else if (out.law == "viscel") {
    // Explicit kn, cn, ks, cs per material; YADE combines two materials in series
    // (1/k = 1/k1 + 1/k2, a zero is left out). Spheres share one value, the plate solves for its own.
    std::optional<double> k_ss, c_ss, k_ps, c_ps;
    for (const Pair& p : pairs) {
      const double k = hooke_stiffness(p, c.characteristic_velocity);
      const double g = hooke_damping(p, k);
      auto same = [](std::optional<double>& slot, double v) {
        if (!slot) slot = v;
        return std::abs(*slot - v) <= kSameValue * std::max(std::abs(v), 1e-300);
      };
      const bool ok = p.plate >= 0 ? (same(k_ps, k) && same(c_ps, g)) : (same(k_ss, k) && same(c_ss, g));
      if (!ok) {
        out.reason = "pairs with different Hooke stiffness or damping cannot share YADE's per-material kn, cn";
        return out;
      }
      pair_list.push_back({{"a", p.a}, {"b", p.b}, {"plate_index", p.plate}});
    }
    // Sphere values: 2K when spheres meet each other (series of two equal halves), else the plate pair's K.
    const double k_s = k_ss ? 2.0 * *k_ss : k_ps.value_or(0.0);
    const double c_s = c_ss ? 2.0 * *c_ss : c_ps.value_or(0.0);
    auto plate_value = [&](std::optional<double> target, double sphere) -> std::optional<double> {
      if (!target || !k_ss) return 0.0;  // no plate, or the sphere alone carries the pair value
      if (*target == 0.0 && sphere == 0.0) return 0.0;
      if (*target <= 0.0 || *target >= sphere) return std::nullopt;
      return *target * sphere / (sphere - *target);
    };
    const auto k_p = plate_value(k_ps, k_s), c_p = plate_value(c_ps, c_s);
    if (!k_p || !c_p) {
      out.reason = "the plate pair's Hooke k_n or g_n cannot be reached in series with the spheres' materials";
      return out;
    }
    for (std::size_t k = 0; k < c.bodies.size(); ++k) {
      const bool is_plate = c.bodies[k].shape == Shape::plate;
      // physics.md eq. (28), Hooke: k_t = k_n, g_t = g_n.
      materials[k]["kn"] = materials[k]["ks"] = is_plate ? *k_p : k_s;
      materials[k]["cn"] = materials[k]["cs"] = is_plate ? *c_p : c_s;
    }
    out.warnings.push_back("YADE's ViscElMat law clamps F_n >= 0: the attractive end of a damped Hooke contact is cut");
  } else {  // cohfrict: linear spring k_n = Hooke's, no damping, elastic-plastic rolling and twisting
    if (!(pairs.size() == 1 && pairs[0].plate >= 0)) {
      out.reason = "CohFrict is mapped for one sphere on a plate only";
      return out;
    }
    const Pair& p = pairs[0];
    const int sphere = p.plate == p.a ? p.b : p.a;
    const double r = c.bodies[sphere].radius;
    const double k_n = hooke_stiffness(p, c.characteristic_velocity);
    const double overlap = p.weight / k_n;
    if (p.spinning > 0.0 && overlap <= 0.0) {
      out.reason = "spinning friction without weight on the plate: no static overlap fixes the contact radius";
      return out;
    }
    // CohFrict: kn = E1 D1 E2 D2 / (E1 D1 + E2 D2); a facet with hertzian = True has D1 -> inf: kn = E2 2 r.
    // poisson is the ratio ks/kn: 1 (physics.md eq. (28), Hooke: k_t = k_n).
    for (std::size_t k = 0; k < c.bodies.size(); ++k) {
      materials[k]["young"] = k_n / (2.0 * r);
      materials[k]["poisson"] = 1.0;
    }
    // physics.md eq. (52): M_t = mu_t r_c |F_n| with the flat-plate contact radius r_c = sqrt(2 r d - d^2) at the
    // static overlap; YADE's limit is maxTwistPl |F_n|, so maxTwistPl = mu_t r_c (set per pair).
    const double contact_radius = std::sqrt(std::max(0.0, 2.0 * r * overlap - overlap * overlap));
    pair_list.push_back({{"a", p.a}, {"b", p.b}, {"plate_index", p.plate},
                         {"rolling_stiffness", kRotationalStiffnessFactor * k_n * r * r},
                         {"twisting_stiffness", kRotationalStiffnessFactor * k_n * r * r},
                         {"rolling_limit", p.rolling * r}, {"twisting_limit", p.spinning * contact_radius}});
    out.warnings.push_back("YADE's CohFrict law has no viscous damping: the input restitution is not honoured "
                           "(the bodies settle with NewtonIntegrator damping 0.5, switched off at the launch)");
  }

  const long settle_steps = std::lround(c.settle_time / c.dt);
  json spec{{"label", c.label}, {"law", out.law}, {"bodies", json::array()}, {"materials", materials},
            {"pairs", pair_list}, {"gravity", vec(c.gravity)}};
  for (const BodySpec& b : c.bodies) spec["bodies"].push_back(body_json(b));
  // Scene-level settings: cases share a scene only if all of these are equal.
  spec["scene"] = {{"law", out.law}, {"dt", c.dt}, {"steps", std::lround(c.duration / c.dt)},
                   {"settle_steps", settle_steps}, {"record_every", c.record_every},
                   {"frame_every", frame_every(c)}, {"track_sliding", frame_every(c) > c.record_every},
                   {"gravity_start_step", c.gravity_start > 0.0 ? std::lround(c.gravity_start / c.dt) : -1L},
                   {"gamma", gamma}, {"moments", out.law == "mindlin" && rolling},
                   {"damping", uses_en ? "en" : "none"},
                   {"settle_damping", out.law == "cohfrict" && settle_steps > 0 ? 0.5 : 0.0},
                   {"plate", out.law == "cohfrict" ? "facet" : "wall"}};
  if (plate >= 0) spec["scene"]["plate_body"] = {body_json(c.bodies[plate]), materials[plate]};
  if (frame_every(c) > c.record_every)
    out.warnings.push_back(fmt::format("YADE frames every {} steps, not every {} (a Python call per frame and case "
                                       "costs ~0.1 ms); the sliding flag still covers every step",
                                       frame_every(c), c.record_every));
  out.spec = std::move(spec);
  out.available = true;
  return out;
}

}  // namespace demcheck::yade
