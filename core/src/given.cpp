#include "demcheck/core/given.h"

#include <tuple>

namespace demcheck {

namespace {

bool hooke(NormalModel m) { return m == NormalModel::hooke; }

// What makes two bodies alike for their contacts: a cloud's beads are one body.
struct BodyKind {
  Shape shape;
  Motion motion;
  std::string material;
  double radius, mass, corner_radius;
  std::string cloud;
  auto tie() const { return std::tie(shape, motion, material, radius, mass, corner_radius, cloud); }
  bool operator==(const BodyKind& o) const { return tie() == o.tie(); }
};

BodyKind kind_of(const Case& c, std::size_t k) {
  const BodySpec& b = c.bodies[k];
  const bool in_cloud = !c.cloud.name.empty() && k >= c.cloud.first_body && b.material == c.cloud.material &&
                        b.name.rfind(c.cloud.name + "_", 0) == 0;
  if (in_cloud) return {b.shape, b.motion, b.material, 0.0, 0.0, 0.0, c.cloud.name};
  return {b.shape, b.motion, b.material, b.radius, b.mass, b.corner_radius, ""};
}

bool can_touch(const BodySpec& i, const BodySpec& j) {
  if (j.shape == Shape::plate) return i.shape != Shape::plate;
  return i.shape == Shape::sphere && j.shape == Shape::sphere;
}

}  // namespace

std::string given_definition(std::string_view name, NormalModel model) {
  const bool h = hooke(model);
  const bool flores = model == NormalModel::flores;
  if (name == "k_n")
    return h ? "N/m: F_n = k_n delta (physics.md eq. (14))"
             : "N/m^1.5: F_n = K delta^(3/2), K = 4/3 E* sqrt(R) (physics.md eq. (17))";
  if (name == "g_n") {
    if (h) return "N s/m: the dashpot -g_n v_n (physics.md eq. (15))";
    if (flores) return "N/m^1.5: c_n v_o = 8/5 K (1 - e)/e, the dashpot -c_n delta^(3/2) v_n (physics.md eq. (21))";
    return "N s/m^1.25: the dashpot -g_n delta^(1/4) v_n (physics.md eq. (19))";
  }
  if (name == "e_n")
    return "-: the restitution the normal spring and dashpot imply (Hooke physics.md eq. (16); Hertz the e that "
           "eqs. (18)-(19) map to g_n, eq. (19a); Flores the e of eq. (21)); a code given e itself: that e, below eps "
           "counted as eps (eq. (23))";
  if (name == "k_t")
    return h ? "N/m: F_t = -k_t delta_t (physics.md eq. (28))"
             : "N/m^1.5: F_t = -k_t delta^(1/2) delta_t, k_t = 8 G* sqrt(R) (physics.md eq. (29))";
  if (name == "g_t")
    return h ? "N s/m: the dashpot -g_t v_t (physics.md eq. (28))"
             : "N s/m^1.25: the dashpot -g_t delta^(1/4) v_t (physics.md eq. (30))";
  if (name == "mu_s") return "-: the Coulomb limit |F_t| <= mu_s |F_n - F_c| (physics.md eq. (33))";
  if (name == "mu_r") return "-: the rolling torque limit mu_r r_i |F_n|, r_i the sphere's radius (physics.md eq. (49))";
  if (name == "mu_t")
    return "-: the spinning torque limit mu_t r_c |F_n| (physics.md eq. (52)), r_c of eq. (54) at the static overlap "
           "under the sphere's weight with the scenario's law";
  return "";
}

std::vector<ContactType> contact_types(const Case& c) {
  std::vector<ContactType> types;
  std::vector<std::pair<BodyKind, BodyKind>> seen;
  for (std::size_t i = 0; i < c.bodies.size(); ++i)
    for (std::size_t j = 0; j < c.bodies.size(); ++j) {
      if (i == j) continue;
      const BodySpec& a = c.bodies[i];
      const BodySpec& b = c.bodies[j];
      // i < j for two spheres; a plate is always j
      if (b.shape != Shape::plate && j < i) continue;
      if (!can_touch(a, b)) continue;
      // two bodies that forces do not move never meet
      if (a.motion != Motion::free && (b.shape == Shape::plate || b.motion != Motion::free)) continue;
      const BodyKind ka = kind_of(c, i), kb = kind_of(c, j);
      bool known = false;
      for (const auto& [x, y] : seen)
        if ((x == ka && y == kb) || (x == kb && y == ka)) known = true;
      if (known) continue;
      seen.emplace_back(ka, kb);
      types.push_back({i, j, a.name + "-" + b.name});
    }
  return types;
}

}  // namespace demcheck
