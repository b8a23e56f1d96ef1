#include "demcheck/analytic/closed_forms.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace demcheck::analytic {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// physics.md eq. (71): the Hertz contact-time coefficient C = 2 (2/5) B(2/5, 1/2) (15/16)^(2/5), with
// B(a, b) = Gamma(a) Gamma(b) / Gamma(a + b): 2.8682657 (the paper's 2.87 is rounded, 6.0e-4 high).
const double hertz_contact_time_coefficient =
    2.0 * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) * std::pow(15.0 / 16.0, 0.4);
// e below this uses ln(eps) (physics.md sec. 2.5): the double machine epsilon, as Chrono does.
constexpr double restitution_floor = std::numeric_limits<double>::epsilon();

}  // namespace

// physics.md eq. (63), Hooke at rest: k_n d = F
double hooke_static_overlap(double load, double normal_stiffness) {
  return load / normal_stiffness;
}

// physics.md eq. (64), Hertz at rest: k_n d^(3/2) = F
double hertz_static_overlap(double load, double normal_stiffness) {
  return std::pow(load / normal_stiffness, 2.0 / 3.0);
}

// physics.md eq. (64), Flores at rest: k_n d^(3/2) = F (the hysteresis term vanishes with v_n)
double flores_static_overlap(double load, double normal_stiffness) {
  return std::pow(load / normal_stiffness, 2.0 / 3.0);
}

// 1/2 M v^2 = 8/15 E* sqrt(R) d_max^(5/2)  ->  d_max = (15 M v^2 / (16 E* sqrt(R)))^(2/5)
double hertz_max_overlap(double effective_mass, double effective_radius, double effective_young,
                         double impact_speed) {
  const double e_sqrt_r = effective_young * std::sqrt(effective_radius);
  return std::pow(15.0 * effective_mass * impact_speed * impact_speed / (16.0 * e_sqrt_r), 0.4);
}

// F_max = k_n d_max^(3/2), k_n = 4/3 E* sqrt(R) (physics.md eqs. (17), (69a))
double hertz_max_force(double effective_radius, double effective_young, double max_overlap) {
  return 4.0 / 3.0 * effective_young * std::sqrt(effective_radius) * std::pow(max_overlap, 1.5);
}

// t_c = C (M^2 / (R E*^2 v))^(1/5), C = 2.8682657 (physics.md eq. (71))
double hertz_contact_time(double effective_mass, double effective_radius, double effective_young,
                          double impact_speed) {
  const double base = effective_mass * effective_mass /
                      (effective_radius * effective_young * effective_young * impact_speed);
  return hertz_contact_time_coefficient * std::pow(base, 0.2);
}

// physics.md eq. (71a): with x = delta / L, L = (M v^2 / k_n)^(2/5) and s = t v / L, law (20) becomes
// x'' = -x^(3/2) (1 + c x'), c = 8/5 (1 - e)/e (v / v_o), x(0) = 0, x'(0) = 1; e' = -x' where x
// returns to 0. M, R, E* and v drop out: e' depends on e and v / v_o only.
double flores_restitution(double restitution, double impact_speed, double characteristic_speed) {
  // physics.md eq. (23): e in [0.01, 1 - eps]; eq. (22): v_o = max(v, v_c)
  const double e = std::clamp(restitution, 0.01, 1.0 - std::numeric_limits<double>::epsilon());
  const double reference_speed = std::max(impact_speed, characteristic_speed);
  const double c = 1.6 * (1.0 - e) / e * (impact_speed / reference_speed);
  constexpr double h = 1e-4;
  constexpr int max_steps = 10'000'000;  // the scaled contact lasts about 3.2 (e = 1) to 10 units
  auto acceleration = [c](double x, double v) { return x > 0.0 ? -std::pow(x, 1.5) * (1.0 + c * v) : 0.0; };
  double x = 0.0, v = 1.0;
  for (int step = 0; step < max_steps; ++step) {
    const double a1 = acceleration(x, v);
    const double x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1, a2 = acceleration(x2, v2);
    const double x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2, a3 = acceleration(x3, v3);
    const double x4 = x + h * v3, v4 = v + h * a3, a4 = acceleration(x4, v4);
    const double x_next = x + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    const double v_next = v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    if (x_next <= 0.0 && v_next < 0.0) {
      // The end of contact between the two steps, by linear interpolation of x; the force there is
      // of order x^(3/2) ~ 0, so v barely changes across the step.
      const double f = x / (x - x_next);
      return -(v + f * (v_next - v));
    }
    x = x_next;
    v = v_next;
  }
  throw std::runtime_error("flores_restitution: the contact did not end");
}

// physics.md eq. (73): phi_th = atan(7/2 mu (1 + e))
double threshold_angle(double friction, double restitution) {
  return std::atan(3.5 * friction * (1.0 + restitution));
}

// physics.md eq. (74): |w'| = 5/2 mu (1 + e) v_n / r
double spin_after(double friction, double restitution, double normal_speed, double radius) {
  return 2.5 * friction * (1.0 + restitution) * std::abs(normal_speed) / radius;
}

// physics.md eq. (75): e_t = 1 - mu (1 + e) / tan(phi), phi >= phi_th only (see header)
double tangential_restitution(double friction, double restitution, double impact_angle) {
  if (impact_angle < threshold_angle(friction, restitution)) return nan;
  return 1.0 - friction * (1.0 + restitution) / std::tan(impact_angle);
}

// physics.md eq. (77): d = v0^2 / (2 mu g)
double sliding_distance(double initial_speed, double friction, double gravity) {
  return initial_speed * initial_speed / (2.0 * friction * gravity);
}

// v(t) = v0 - mu g t = 0
double sliding_stop_time(double initial_speed, double friction, double gravity) {
  return initial_speed / (friction * gravity);
}

// Solid sphere: I = 2/5 m r^2
double solid_sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

// physics.md sec. 7.6-7.7 closed forms; M_r = mu_r r F_n with F_n = m g (physics.md sec. 5).
RollingPrediction rolling(double initial_speed, double friction, double rolling_friction,
                          double radius, double mass, double gravity, double inertia) {
  RollingPrediction out;
  const double normal_force = mass * gravity;
  out.rolling_torque = rolling_friction * radius * normal_force;
  // While sliding: dv/dt = -mu g, dw/dt = (mu m g r - M_r) / I.
  const double deceleration = friction * gravity;
  const double spin_up = (friction * normal_force * radius - out.rolling_torque) / inertia;
  if (spin_up <= 0.0) {
    // The rolling torque holds the spin at zero; the sphere slides to rest (physics.md eqs. (77)-(78)).
    out.slip_end_time = sliding_stop_time(initial_speed, friction, gravity);
    out.slip_end_speed = 0.0;
    out.stop_time = out.slip_end_time;
    out.stop_distance = sliding_distance(initial_speed, friction, gravity);
    return out;
  }
  // Slip ends when v0 - mu g t = (dw/dt) t r.
  const double t1 = initial_speed / (deceleration + spin_up * radius);
  out.slip_end_time = t1;
  out.slip_end_speed = initial_speed - deceleration * t1;
  const double slide_distance = initial_speed * t1 - 0.5 * deceleration * t1 * t1;
  // Rolling without slip: a = M_r / (r (m + I / r^2)).
  const double rolling_deceleration =
      out.rolling_torque / (radius * (mass + inertia / (radius * radius)));
  if (rolling_deceleration <= 0.0) {
    // mu_r = 0: a rigid sphere rolls forever.
    out.stop_time = infinity;
    out.stop_distance = infinity;
    return out;
  }
  const double v1 = out.slip_end_speed;
  out.stop_time = t1 + v1 / rolling_deceleration;
  out.stop_distance = slide_distance + v1 * v1 / (2.0 * rolling_deceleration);
  return out;
}

// physics.md eq. (52): |M_t| = mu_t r_c |F_n|
double spinning_torque(double spinning_friction, double contact_radius, double normal_force) {
  return spinning_friction * contact_radius * std::abs(normal_force);
}

// I dw/dt = -M_t  ->  t = I w0 / M_t
double spin_stop_time(double inertia, double initial_spin, double torque) {
  return inertia * std::abs(initial_spin) / torque;
}

// physics.md sec. 7.2: holds iff F_c > m g; F_c == m g is reported, not asserted.
Hold cohesion_holds(double cohesion_force, double mass, double gravity) {
  const double weight = mass * gravity;
  const double scale = std::max(std::abs(cohesion_force), std::abs(weight));
  if (std::abs(cohesion_force - weight) <= knife_edge_relative_width * scale) {
    return Hold::knife_edge;
  }
  return cohesion_force > weight ? Hold::holds : Hold::separates;
}

// Hanging body at rest: F_c - m g - F_elastic = 0
double settled_elastic_force(double cohesion_force, double mass, double gravity) {
  return cohesion_force - mass * gravity;
}

// F_elastic - F_c = -m g
double settled_net_force(double mass, double gravity) { return -mass * gravity; }

// physics.md eq. (59): xi = g_n / sqrt(4 M k_n)
double hooke_damping_ratio(double normal_damping, double effective_mass, double normal_stiffness) {
  return normal_damping / std::sqrt(4.0 * effective_mass * normal_stiffness);
}

// physics.md eq. (58): t_c = pi sqrt(M / (k_n (1 - xi^2)))
double hooke_contact_time(double effective_mass, double normal_stiffness, double normal_damping) {
  const double xi = hooke_damping_ratio(normal_damping, effective_mass, normal_stiffness);
  const double undamped_fraction = 1.0 - xi * xi;
  if (undamped_fraction <= 0.0) return infinity;
  return pi * std::sqrt(effective_mass / (normal_stiffness * undamped_fraction));
}

// physics.md eq. (71b): d(t) = (v / w_d) exp(-xi w_n t) sin(w_d t) peaks where tan(w_d t) = w_d / (xi w_n),
// and there sin(w_d t) = sqrt(1 - xi^2).
double hooke_max_overlap(double effective_mass, double normal_stiffness, double normal_damping, double impact_speed) {
  const double xi = hooke_damping_ratio(normal_damping, effective_mass, normal_stiffness);
  if (xi >= 1.0) return nan;
  const double w_n = std::sqrt(normal_stiffness / effective_mass);
  const double root = std::sqrt(1.0 - xi * xi);
  return impact_speed / w_n * std::exp(-xi / root * std::atan2(root, xi));
}

}  // namespace demcheck::analytic
