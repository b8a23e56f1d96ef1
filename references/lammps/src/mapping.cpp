#include "mapping.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "demcheck/parameterisation/parameterisation.h"

namespace demcheck::lammps::detail {

namespace {

// Rolling and twisting springs: angular frequency 0.05 / dt (20 x 2 pi steps per period), so the
// elastic part of sds is a few 1e-7 rad and stays stable; critically damped so that a stopped
// sphere does not ring. Their Coulomb limit is the only part meant to act.
constexpr double kSpringFrequencyTimesDt = 0.05;
constexpr double kCriticalDamping = 2.0;  // g = 2 sqrt(k I)
// Solid sphere: I = 2/5 m r^2.
constexpr double kSphereInertiaFactor = 0.4;

// Shortest text that reads back to the same double.
std::string g17(double v) { return fmt::format("{}", v); }

double inertia(const BodySpec& b) { return kSphereInertiaFactor * b.mass * b.radius * b.radius; }

namespace param = demcheck::parameterisation;

struct Effective {
  double radius, mass, young, shear;
  param::MixedCoefficients mixed;
};

Effective effective(const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate) {
  const Material& mi = c.materials.at(i.material);
  const Material& mj = c.materials.at(j.material);
  Effective e{};
  e.radius = j_plate ? i.radius : param::effective_radius(i.radius, j.radius);
  e.mass = j_plate ? i.mass : param::effective_mass(i.mass, j.mass);
  e.young = param::effective_young(mi.young, mi.poisson, mj.young, mj.poisson);
  e.shear = param::effective_shear(mi.young, mi.poisson, mj.young, mj.poisson);
  e.mixed = param::mixed_coefficients(mi, mj);
  return e;
}

// Rolling sds (pair_granular.rst "rolling sds k_roll gamma_roll mu_roll"): torque R_eff |f_r| with
// f_r = -k s - g v_roll, v_roll = R_eff (w_i - w_j) x n, limited to mu_roll |F_n|. Ours is
// mu_r r_i |F_n|, so mu_roll = mu_r r_i / R_eff; k from the spring frequency with I of body i.
void set_rolling(DeckCoefficients& d, const Case& c, const BodySpec& i, const Effective& e) {
  const double mu = e.mixed.rolling_friction;
  if (mu <= 0.0) return;
  const double omega = kSpringFrequencyTimesDt / c.dt;
  const double reff = e.radius;
  d.rolling = true;
  d.rolling_k = omega * omega * inertia(i) / (reff * reff);
  d.rolling_g = kCriticalDamping * std::sqrt(d.rolling_k * inertia(i)) / reff;
  d.rolling_mu = mu * i.radius / reff;
}

// Twisting sds: torque -k theta - g w_twist, limited to mu_tw |F_n| (mu_tw a length).
void set_twisting(DeckCoefficients& d, const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate,
                  const Effective& e, Mapping mapping) {
  const double mu = e.mixed.spinning_friction;
  if (mu <= 0.0) return;
  d.twisting = true;
  if (mapping == Mapping::naive) {
    d.marshall = true;
    return;
  }
  if (!j_plate) throw std::logic_error("twisting between two spheres is not mapped");
  const double omega = kSpringFrequencyTimesDt / c.dt;
  d.twisting_k = omega * omega * inertia(i);
  d.twisting_g = kCriticalDamping * std::sqrt(d.twisting_k * inertia(i));
  d.twisting_mu = mu * static_contact_radius(c, i, j);
}

// The static overlap under the body's weight with the scenario's law (0 without gravity along the
// plate's normal): the overlap the common definition of mu_t takes r_c at.
double static_overlap_on(const Case& c, const BodySpec& body, const BodySpec& plate, const Effective& e) {
  const double weight = body.mass * std::abs(c.gravity.dot(plate.normal.normalized()));
  return param::static_overlap(c.model, weight, {e.young, e.radius, e.mass, c.characteristic_velocity});
}

}  // namespace

double tsuji_polynomial(double x) {
  constexpr double a[] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double value = 0.0;
  for (int k = 6; k >= 0; --k) value = value * x + a[k];
  return value;
}

double hertz_alpha(double restitution) {
  const double log_e = std::log(std::max(restitution, std::numeric_limits<double>::epsilon()));
  return std::sqrt(5.0) * (-log_e) / std::sqrt(kPi * kPi + log_e * log_e);
}

double tsuji_coefficient(double restitution) {
  // The polynomial decreases monotonically on [-0.5, 1.1] from 11.3 to -0.032 (its minimum is at 1.119) (checked by the tests),
  // which brackets every target in [0, sqrt(5)).
  double lo = -0.5, hi = 1.1;
  const double target = hertz_alpha(restitution);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_polynomial(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double static_contact_radius(const Case& c, const BodySpec& body, const BodySpec& plate) {
  const Effective e = effective(c, body, plate, true);
  const double weight = body.mass * std::abs(c.gravity.dot(plate.normal.normalized()));
  const double overlap =
      param::static_overlap(c.model, weight, {e.young, e.radius, e.mass, c.characteristic_velocity});
  return std::sqrt(std::max(0.0, 2.0 * body.radius * overlap - overlap * overlap));
}

DeckCoefficients deck_coefficients(const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate,
                                   Mapping mapping) {
  const Effective e = effective(c, i, j, j_plate);
  DeckCoefficients d;
  d.model = c.model;
  d.mu = e.mixed.friction;
  if (c.model == NormalModel::hooke) {
    // F = kn delta - g_n v_n exactly (damping velocity), tangential spring k_t = k_n, dashpot
    // xgammat * g_n with xgammat = 1 (physics.md eq. (28): g_t = g_n).
    d.kn = param::hooke_stiffness(e.young, e.radius, e.mass, c.characteristic_velocity);
    d.damping = param::hooke_damping(e.mass, d.kn, e.mixed.restitution);
    d.kt = d.kn;
    d.xgammat = 1.0;
  } else if (c.model == NormalModel::hertz) {
    if (mapping == Mapping::workaround) {
      d.kn = 4.0 / 3.0 * e.young;  // LAMMPS: F = kn a delta, a = sqrt(R delta)
      d.kt = 8.0 * e.shear;        // LAMMPS mindlin: k_t a, ours 8 G* sqrt(R delta)
      d.damping = tsuji_coefficient(e.mixed.restitution);
      // Tangential dashpot: LAMMPS uses xgammat * alpha sqrt(M kn a); ours is
      // factor sqrt(5/6) sqrt(M kt a) against factor sqrt(5/6) sqrt(3/2 M kn a): xgammat = sqrt(kt / (1.5 kn)).
      d.xgammat = std::sqrt(d.kt / (1.5 * d.kn));
    } else {
      const Material& m = c.materials.at(i.material);
      d.material = true;
      d.young = m.young;
      d.restitution = e.mixed.restitution;
      d.poisson = m.poisson;
      d.xgammat = 1.0;
    }
  } else {
    throw std::logic_error("no LAMMPS counterpart for this normal model");
  }
  set_rolling(d, c, i, e);
  set_twisting(d, c, i, j, j_plate, e, mapping);
  d.limit_damping = c.no_tension;
  return d;
}

std::string contact_coefficients(const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate,
                                 Mapping mapping) {
  const DeckCoefficients d = deck_coefficients(c, i, j, j_plate, mapping);
  std::string text;
  if (d.model == NormalModel::hooke)
    text = fmt::format("hooke {} {} damping velocity tangential linear_history {} 1.0 {}", g17(d.kn), g17(d.damping),
                       g17(d.kt), g17(d.mu));
  else if (!d.material)
    text = fmt::format("hertz {} {} damping tsuji tangential mindlin {} {} {}", g17(d.kn), g17(d.damping), g17(d.kt),
                       g17(d.xgammat), g17(d.mu));
  else
    text = fmt::format("hertz/material {} {} {} damping tsuji tangential mindlin NULL 1.0 {}", g17(d.young),
                       g17(d.restitution), g17(d.poisson), g17(d.mu));
  if (d.rolling) text += fmt::format(" rolling sds {} {} {}", g17(d.rolling_k), g17(d.rolling_g), g17(d.rolling_mu));
  if (d.twisting)
    text += d.marshall ? std::string(" twisting marshall")
                       : fmt::format(" twisting sds {} {} {}", g17(d.twisting_k), g17(d.twisting_g), g17(d.twisting_mu));
  if (d.limit_damping) text += " limit_damping";
  return text;
}

std::vector<GivenParameter> given_parameters(const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate,
                                             Mapping mapping, const std::string& contact) {
  const DeckCoefficients d = deck_coefficients(c, i, j, j_plate, mapping);
  const Effective e = effective(c, i, j, j_plate);
  const std::string where = j_plate ? "wall/gran " : "pair_coeff ";
  std::vector<GivenParameter> given;
  auto add = [&](const std::string& name, const std::string& keyword, double value, const std::string& unit,
                 double normalised) {
    given.push_back({contact, name, where + keyword, value, unit, normalised, given_definition(name, c.model)});
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (d.model == NormalModel::hooke) {
    add("k_n", "hooke k_n", d.kn, "N/m", d.kn);
    add("g_n", "hooke damping (damping velocity)", d.damping, "N s/m", d.damping);
    add("e_n", "hooke damping (damping velocity)", d.damping, "N s/m", param::hooke_restitution(e.mass, d.kn, d.damping));
    add("k_t", "linear_history k_t", d.kt, "N/m", d.kt);
    add("g_t", "linear_history x_gamma,t", d.xgammat, "-", d.xgammat * d.damping);
  } else {
    const double root_r = std::sqrt(e.radius);
    double kn = d.kn, kt = d.kt, alpha = 0.0;
    if (d.material) {
      // LAMMPS 29Sep2021: between two atoms kn = 4/3 E*(E, E, nu, nu) and mindlin NULL kt = 8 G*(E, E, nu, nu);
      // fix wall/gran: kn = 4/3 E / (2 (1 - nu)) and kt = E/4 (2 - nu)(1 + nu) (measured: a deck with these
      // explicit values gives the bit-identical trajectory, docs/references/lammps.md).
      const double nu = d.poisson;
      kn = j_plate ? 4.0 / 3.0 * d.young / (2.0 * (1.0 - nu)) : 4.0 / 3.0 * d.young / (2.0 * (1.0 - nu * nu));
      kt = j_plate ? d.young / 4.0 * (2.0 - nu) * (1.0 + nu) : 8.0 * d.young / (4.0 * (2.0 - nu) * (1.0 + nu));
      alpha = tsuji_polynomial(d.restitution);
      add("k_n", "hertz/material E", d.young, "Pa", kn * root_r);
      add("g_n", "damping tsuji (hertz/material e)", d.restitution, "-", alpha * std::sqrt(e.mass * kn * root_r));
      add("e_n", "damping tsuji (hertz/material e)", d.restitution, "-",
          param::hertz_restitution(e.mass, kn * root_r, alpha * std::sqrt(e.mass * kn * root_r)));
      add("k_t", "mindlin NULL (from E, nu)", nan, "-", kt * root_r);
    } else {
      alpha = tsuji_polynomial(d.damping);
      add("k_n", "hertz kn", d.kn, "N/m^2", kn * root_r);
      add("g_n", "damping tsuji (hertz damping argument)", d.damping, "-", alpha * std::sqrt(e.mass * kn * root_r));
      add("e_n", "damping tsuji (hertz damping argument)", d.damping, "-",
          param::hertz_restitution(e.mass, kn * root_r, alpha * std::sqrt(e.mass * kn * root_r)));
      add("k_t", "mindlin k_t", d.kt, "N/m^2", kt * root_r);
    }
    add("g_t", "mindlin x_gamma,t", d.xgammat, "-", d.xgammat * alpha * std::sqrt(e.mass * kn * root_r));
  }
  add("mu_s", d.model == NormalModel::hooke ? "linear_history mu" : "mindlin mu", d.mu, "-", d.mu);
  if (d.rolling) add("mu_r", "rolling sds mu_roll", d.rolling_mu, "-", d.rolling_mu * e.radius / i.radius);
  if (d.twisting) {
    const double overlap = j_plate ? static_overlap_on(c, i, j, e) : nan;
    const double contact_radius = std::sqrt(std::max(0.0, 2.0 * i.radius * overlap - overlap * overlap));
    if (d.marshall)  // twisting limit 2/3 a mu_s |F_n|, a = sqrt(R delta), at the static overlap
      add("mu_t", "twisting marshall (2/3 a mu_s)", nan, "-",
          2.0 / 3.0 * std::sqrt(e.radius * overlap) * d.mu / contact_radius);
    else
      add("mu_t", "twisting sds mu_tw", d.twisting_mu, "m", d.twisting_mu / contact_radius);
  }
  return given;
}

}  // namespace demcheck::lammps::detail
