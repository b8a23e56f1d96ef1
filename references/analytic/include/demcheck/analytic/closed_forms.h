// Closed-form predictions for the seven two-body tests of Sunday et al. 2020 (physics.md sec. 7).
// Pure functions, SI units. Each cites the docs/physics.md section and
// equation it implements. Written independently of solver/: the harness compares the two.
#pragma once

#include <limits>

#include "demcheck/core/vocabulary.h"
#include "demcheck/parameterisation/parameterisation.h"

namespace demcheck::analytic {

// A plate's radius and a plate's or fixed body's mass (physics.md sec. 1).
inline constexpr double infinity = std::numeric_limits<double>::infinity();

// The effective values, stiffnesses, damping and cohesion laws are the parameterisation's (the
// module every reference takes its inputs from, written apart from the solver).
using parameterisation::cohesion_force;
using parameterisation::effective_mass;
using parameterisation::effective_radius;
using parameterisation::effective_shear;
using parameterisation::effective_young;
using parameterisation::flat_contact_radius;
using parameterisation::sphere_contact_radius;
using parameterisation::hertz_stiffness;
using parameterisation::hooke_damping;
using parameterisation::hooke_stiffness;
using parameterisation::normal_stiffness;
using parameterisation::PairStiffness;
using parameterisation::static_overlap;



// Static overlap under a steady compressive load F (damping and cohesion play no part at rest):
// physics.md eq. (63): k_n d = F  ->  d = F / k_n.
double hooke_static_overlap(double load, double normal_stiffness);
// physics.md eq. (64): k_n d^(3/2) = F  ->  d = (F / k_n)^(2/3).
double hertz_static_overlap(double load, double normal_stiffness);
// physics.md eq. (64): elastic part k_n d^(3/2) as Hertz  ->  d = (F / k_n)^(2/3).
double flores_static_overlap(double load, double normal_stiffness);


// ---- Test 3, normal impact: elastic Hertz collision (e = 1) -------------------------------
// Energy balance 1/2 M v^2 = 2/5 k_n d_max^(5/2) with k_n = 4/3 E* sqrt(R) (physics.md eq. (17)):
// d_max = (15 M v^2 / (16 E* sqrt(R)))^(2/5), v the relative impact speed.
double hertz_max_overlap(double effective_mass, double effective_radius, double effective_young,
                         double impact_speed);
// The largest force of that impact, at d_max: F_max = 4/3 E* sqrt(R) d_max^(3/2) (physics.md eq. (69a)).
double hertz_max_force(double effective_radius, double effective_young, double max_overlap);
// Hertz contact duration: t_c = C (M^2 / (R E*^2 v))^(1/5), C = 2 (2/5) B(2/5, 1/2) (15/16)^(2/5)
// = 2.8682657 (physics.md eq. (71); the same law, integrated).
double hertz_contact_time(double effective_mass, double effective_radius, double effective_young,
                          double impact_speed);

// ---- Test 3, normal impact: the restitution the Flores law returns (physics.md eq. (71a)) ----------
// Flores' hysteresis damping (physics.md eqs. (20)-(22)) returns e' = e only for e near 1. Its own
// e' follows from the one-dimensional contact alone, scaled free of M, k_n and v: integrated here
// (classical Runge-Kutta, step 1e-4 of the scaled time, the end of contact interpolated), to about
// 1e-12. `impact_speed` is the relative normal speed when the contact begins, `characteristic_speed`
// the scenario's v_c (v_o = max of the two, eq. (22)); e is clamped as eq. (23) says.
double flores_restitution(double restitution, double impact_speed, double characteristic_speed);

// ---- Test 4, oblique impact of a non-rotating sphere on a plate (physics.md sec. 7.4) -----------------
// physics.md eq. (73): phi_th = atan(7/2 mu (1 + e)) [rad], from the plate normal.
double threshold_angle(double friction, double restitution);
// physics.md eq. (74): |w'| = 5/2 mu (1 + e) v_n / r (the paper's minus sign is the sense of spin).
// Valid in the full-sliding regime (phi >= phi_th).
double spin_after(double friction, double restitution, double normal_speed, double radius);
// physics.md eq. (75): e_t = 1 - mu (1 + e) / tan(phi), the ratio of the centre's tangential speeds
// after/before. Returns NaN for phi < phi_th: there the contact sticks before it ends, and for a
// compliant contact the outcome depends on the tangential stiffness and damping (the tangential
// spring may even reverse the contact-point velocity); no model-free closed form exists. The rigid
// limit's 5/7 is not that of any compliant contact (physics.md sec. 7.4).
double tangential_restitution(double friction, double restitution, double impact_angle);

// ---- Test 5, sliding (physics.md sec. 7.5, eq. (77)) -------------------------------------------
// d = v0^2 / (2 mu g)
double sliding_distance(double initial_speed, double friction, double gravity);
// t = v0 / (mu g): constant deceleration mu g until rest.
double sliding_stop_time(double initial_speed, double friction, double gravity);

// ---- Test 6, rolling (physics.md sec. 7.6, rolling torque eq. (49)) ------------------------
// Moment of inertia of a solid sphere, I = 2/5 m r^2.
double solid_sphere_inertia(double mass, double radius);

struct RollingPrediction {
  double slip_end_time = 0.0;    // [s] when v = w r
  double slip_end_speed = 0.0;   // [m/s] centre speed then
  double stop_time = 0.0;        // [s]
  double stop_distance = 0.0;    // [m] centre travel from t = 0 to rest
  double rolling_torque = 0.0;   // [N m] M_r = mu_r r m g
};
// A rigid sphere of radius r, mass m, inertia I, launched at v0 with no spin on a level plate.
// Sliding: dv/dt = -mu g, dw/dt = (mu m g r - M_r) / I; slip ends at v = w r; then rolling without
// slip decelerates at a = M_r / (r (m + I / r^2)). If M_r >= mu m g r the sphere never spins up
// (the rolling torque cannot reverse the rotation, physics.md sec. 5) and slides to rest: slip ends at rest.
RollingPrediction rolling(double initial_speed, double friction, double rolling_friction,
                          double radius, double mass, double gravity, double inertia);

// |M_t| = mu_t r_c |F_n| (physics.md eq. (52), unit direction factor).
double spinning_torque(double spinning_friction, double contact_radius, double normal_force);
// Constant torque decelerates the spin to rest at t = I w0 / M_t.
double spin_stop_time(double inertia, double initial_spin, double torque);


enum class Hold { holds, separates, knife_edge };
// Relative width of the knife edge F_c == m g: inside it, the outcome is reported, not asserted.
inline constexpr double knife_edge_relative_width = 1e-12;
// A body of mass m hanging under gravity g from a fixed one by cohesion F_c holds iff F_c > m g
// (physics.md sec. 7.2); F_c == m g within knife_edge_relative_width is the knife edge.
Hold cohesion_holds(double cohesion_force, double mass, double gravity);
// Held at rest: elastic force k_n d^p = F_c - m g (repulsive, N); balance of the hanging body.
double settled_elastic_force(double cohesion_force, double mass, double gravity);
// Held at rest: elastic minus cohesion = -m g (the contact carries the weight in tension).
double settled_net_force(double mass, double gravity);

// ---- Time step (physics.md sec. 6.3, eqs. (58)-(59)) --------------------------------------
// xi = g_n / sqrt(4 M k_n)
double hooke_damping_ratio(double normal_damping, double effective_mass, double normal_stiffness);
// t_c = pi sqrt(M / (k_n (1 - xi^2))); infinite at critical damping (xi = 1).
double hooke_contact_time(double effective_mass, double normal_stiffness, double normal_damping);
// physics.md eq. (71b): the largest overlap of a Hooke impact at speed v, d_max = (v / w_n)
// exp(-xi / sqrt(1 - xi^2) atan(sqrt(1 - xi^2) / xi)), w_n = sqrt(k_n / M); NaN at xi >= 1.
double hooke_max_overlap(double effective_mass, double normal_stiffness, double normal_damping, double impact_speed);

}  // namespace demcheck::analytic
