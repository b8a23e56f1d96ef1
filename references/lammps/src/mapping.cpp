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
std::string rolling_text(const Case& c, const BodySpec& i, const Effective& e) {
  const double mu = e.mixed.rolling_friction;
  if (mu <= 0.0) return "";
  const double omega = kSpringFrequencyTimesDt / c.dt;
  const double reff = e.radius;
  const double stiffness = omega * omega * inertia(i) / (reff * reff);
  const double damping = kCriticalDamping * std::sqrt(stiffness * inertia(i)) / reff;
  return fmt::format(" rolling sds {} {} {}", g17(stiffness), g17(damping), g17(mu * i.radius / reff));
}

// Twisting sds: torque -k theta - g w_twist, limited to mu_tw |F_n| (mu_tw a length).
std::string twisting_text(const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate, const Effective& e,
                          Mapping mapping) {
  const double mu = e.mixed.spinning_friction;
  if (mu <= 0.0) return "";
  if (mapping == Mapping::naive) return " twisting marshall";
  if (!j_plate) throw std::logic_error("twisting between two spheres is not mapped");
  const double omega = kSpringFrequencyTimesDt / c.dt;
  const double stiffness = omega * omega * inertia(i);
  const double damping = kCriticalDamping * std::sqrt(stiffness * inertia(i));
  return fmt::format(" twisting sds {} {} {}", g17(stiffness), g17(damping),
                     g17(mu * static_contact_radius(c, i, j)));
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

std::string contact_coefficients(const Case& c, const BodySpec& i, const BodySpec& j, bool j_plate,
                                 Mapping mapping) {
  const Effective e = effective(c, i, j, j_plate);
  const double mu = e.mixed.friction;
  std::string text;
  if (c.model == NormalModel::hooke) {
    // F = kn delta - g_n v_n exactly (damping velocity), tangential spring k_t = k_n, dashpot
    // xgammat * g_n with xgammat = 1 (physics.md eq. (28): g_t = g_n).
    const double kn = param::hooke_stiffness(e.young, e.radius, e.mass, c.characteristic_velocity);
    const double damping = param::hooke_damping(e.mass, kn, e.mixed.restitution);
    text = fmt::format("hooke {} {} damping velocity tangential linear_history {} 1.0 {}", g17(kn), g17(damping),
                       g17(kn), g17(mu));
  } else if (c.model == NormalModel::hertz) {
    const double kn = 4.0 / 3.0 * e.young;  // LAMMPS: F = kn a delta, a = sqrt(R delta)
    const double kt = 8.0 * e.shear;        // LAMMPS mindlin: k_t a, ours 8 G* sqrt(R delta)
    if (mapping == Mapping::workaround) {
      // Tangential dashpot: LAMMPS uses xgammat * alpha sqrt(M kn a); ours is
      // factor sqrt(5/6) sqrt(M kt a) against factor sqrt(5/6) sqrt(3/2 M kn a): xgammat = sqrt(kt / (1.5 kn)).
      text = fmt::format("hertz {} {} damping tsuji tangential mindlin {} {} {}", g17(kn),
                         g17(tsuji_coefficient(e.mixed.restitution)), g17(kt), g17(std::sqrt(kt / (1.5 * kn))),
                         g17(mu));
    } else {
      const Material& m = c.materials.at(i.material);
      text = fmt::format("hertz/material {} {} {} damping tsuji tangential mindlin NULL 1.0 {}", g17(m.young),
                         g17(e.mixed.restitution), g17(m.poisson), g17(mu));
    }
  } else {
    throw std::logic_error("no LAMMPS counterpart for this normal model");
  }
  text += rolling_text(c, i, e);
  text += twisting_text(c, i, j, j_plate, e, mapping);
  if (c.no_tension) text += " limit_damping";
  return text;
}

}  // namespace demcheck::lammps::detail
