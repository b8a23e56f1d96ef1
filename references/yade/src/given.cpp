// What a YADE script gives YADE for each contact type of a case (given.h), read from the numbers
// map_case writes into the script, with YADE's own derivations (docs/references/yade.md, "What YADE
// is given"): Hertz-Mindlin K = 4/3 E* sqrt(R) (a hertzian wall: R = r) and k_t = 2 sqrt(4 R) G / (2 - nu)
// with G and nu the means of the two materials' (Ip2_FrictMat_FrictMat_MindlinPhys), the dashpot
// h(en) sqrt(2 E* sqrt(R) M) delta^(1/4) in both directions (cs = cn); ViscEl's
// per-material kn, cn, ks, cs combined in series (1/k = 1/k_1 + 1/k_2, a zero left out); CohFrict's
// kn = young 2 r on a facet, ks = poisson kn, no dashpot.
#include <algorithm>
#include <cmath>
#include <limits>

#include "demcheck/parameterisation/parameterisation.h"
#include "demcheck/yade/yade.h"

namespace demcheck::yade {

namespace {

// YADE's series combination of two materials' values; a zero is left out.
double series(double a, double b) {
  if (a == 0.0) return b;
  if (b == 0.0) return a;
  return a * b / (a + b);
}

double radius_of(const BodySpec& b) {
  return b.shape == Shape::plate ? std::numeric_limits<double>::infinity() : b.radius;
}

}  // namespace

std::vector<GivenParameter> given_parameters(const Case& c) {
  std::vector<GivenParameter> given;
  const CaseMapping mapping = map_case(c);
  if (!mapping.available) return given;
  const nlohmann::json& materials = mapping.spec.at("materials");
  const nlohmann::json& pairs = mapping.spec.at("pairs");
  for (const ContactType& type : contact_types(c)) {
    const nlohmann::json* pair = nullptr;
    for (const nlohmann::json& p : pairs) {
      const std::size_t a = p.at("a").get<std::size_t>(), b = p.at("b").get<std::size_t>();
      if ((a == type.i && b == type.j) || (a == type.j && b == type.i)) pair = &p;
    }
    if (pair == nullptr) continue;  // a pair the script does not list never touches in YADE
    const BodySpec& bi = c.bodies[type.i];
    const BodySpec& bj = c.bodies[type.j];
    const bool plate = bj.shape == Shape::plate;
    const nlohmann::json& mi = materials.at(type.i);
    const nlohmann::json& mj = materials.at(type.j);
    const double radius = parameterisation::effective_radius(radius_of(bi), radius_of(bj));
    const double mass = parameterisation::effective_mass(
        parameterisation::response_mass_of(bi), parameterisation::response_mass_of(bj));
    auto add = [&](const std::string& name, const std::string& keyword, double value, const std::string& unit,
                   double normalised) {
      given.push_back({type.name, name, keyword, value, unit, normalised, given_definition(name, c.model)});
    };
    const double friction = std::min(mi.at("friction").get<double>(), mj.at("friction").get<double>());
    if (mapping.law == "mindlin") {
      const double ea = mi.at("young").get<double>(), eb = mj.at("young").get<double>();
      const double va = mi.at("poisson").get<double>(), vb = mj.at("poisson").get<double>();
      const double young_eff = parameterisation::effective_young(ea, va, eb, vb);
      const double shear = (ea / (2.0 * (1.0 + va)) + eb / (2.0 * (1.0 + vb))) / 2.0;
      const double poisson = (va + vb) / 2.0;
      add("k_n", "FrictMat young (of " + bi.name + ")", ea, "Pa", 4.0 / 3.0 * young_eff * std::sqrt(radius));
      // MindlinPhys alpha = h(en) sqrt(2 E* sqrt(R)) and cn = alpha sqrt(M) delta^(1/4): the coefficient of
      // delta^(1/4) v_n is h(en) sqrt(2 E* sqrt(R) M), and the shear dashpot cs = cn.
      const double en = pair->at("en").get<double>();
      const double k_n = 4.0 / 3.0 * young_eff * std::sqrt(radius);
      const double g_n = parameterisation::hertz_damping_factor(en) * std::sqrt(2.0 * young_eff * std::sqrt(radius) * mass);
      add("g_n", "Ip2_FrictMat_FrictMat_MindlinPhys en", en, "-", g_n);
      add("e_n", "Ip2_FrictMat_FrictMat_MindlinPhys en", en, "-", parameterisation::hertz_restitution(mass, k_n, g_n));
      add("k_t", "FrictMat poisson (of " + bi.name + ")", va, "-", 2.0 * std::sqrt(4.0 * radius) * shear / (2.0 - poisson));
      add("g_t", "Ip2_FrictMat_FrictMat_MindlinPhys es (cs = cn)", en, "-", g_n);
      add("mu_s", "FrictMat frictionAngle = atan(mu)", friction, "-", friction);
      if (pair->contains("rolling_limit"))
        add("mu_r", "MindlinPhys maxBendPl", pair->at("rolling_limit").get<double>(), "m",
            pair->at("rolling_limit").get<double>() / bi.radius);
    } else if (mapping.law == "viscel") {
      const double kn = series(mi.at("kn").get<double>(), mj.at("kn").get<double>());
      const double cn = series(mi.at("cn").get<double>(), mj.at("cn").get<double>());
      const double ks = series(mi.at("ks").get<double>(), mj.at("ks").get<double>());
      const double cs = series(mi.at("cs").get<double>(), mj.at("cs").get<double>());
      add("k_n", "ViscElMat kn (of " + bi.name + ")", mi.at("kn").get<double>(), "N/m", kn);
      add("g_n", "ViscElMat cn (of " + bi.name + ")", mi.at("cn").get<double>(), "N s/m", cn);
      add("e_n", "ViscElMat cn (of " + bi.name + ")", mi.at("cn").get<double>(), "N s/m",
          parameterisation::hooke_restitution(mass, kn, cn));
      add("k_t", "ViscElMat ks (of " + bi.name + ")", mi.at("ks").get<double>(), "N/m", ks);
      add("g_t", "ViscElMat cs (of " + bi.name + ")", mi.at("cs").get<double>(), "N s/m", cs);
      add("mu_s", "ViscElMat frictionAngle = atan(mu)", friction, "-", friction);
    } else {  // cohfrict: one sphere on a facet, kn = young 2 r, ks = poisson kn, no dashpot
      const double kn = mj.at("young").get<double>() * 2.0 * bi.radius;
      add("k_n", "CohFrictMat young", mj.at("young").get<double>(), "Pa", kn);
      add("g_n", "CohFrictMat (no dashpot)", 0.0, "N s/m", 0.0);
      add("e_n", "CohFrictMat (no dashpot)", 0.0, "N s/m", 1.0);
      add("k_t", "CohFrictMat poisson = ks/kn", mj.at("poisson").get<double>(), "-",
          mj.at("poisson").get<double>() * kn);
      add("g_t", "CohFrictMat (no dashpot)", 0.0, "N s/m", 0.0);
      add("mu_s", "CohFrictMat frictionAngle = atan(mu)", friction, "-", friction);
      const double rolling_limit = pair->at("rolling_limit").get<double>();
      if (rolling_limit > 0.0) add("mu_r", "CohFrictPhys maxRollPl", rolling_limit, "m", rolling_limit / bi.radius);
      const double twisting_limit = pair->at("twisting_limit").get<double>();
      if (twisting_limit > 0.0 && plate) {
        const double weight = bi.mass * std::abs(c.gravity.dot(bj.normal.normalized()));
        const double overlap = weight / kn;  // the static overlap of this linear spring (Hooke, the scenario's law)
        const double contact_radius = std::sqrt(std::max(0.0, 2.0 * bi.radius * overlap - overlap * overlap));
        add("mu_t", "CohFrictPhys maxTwistPl", twisting_limit, "m", twisting_limit / contact_radius);
      }
    }
  }
  return given;
}

}  // namespace demcheck::yade
