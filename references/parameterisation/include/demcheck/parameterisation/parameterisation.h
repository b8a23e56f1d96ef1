// From a scenario's physical parameters (E, nu, e, mu, radii, masses) to the coefficients of a
// contact law: effective values, the pair's mixed coefficients, stiffnesses, damping, cohesion and
// static overlaps. Every reference code (LAMMPS, Bullet, ...) and the closed forms take their inputs
// from here. It is written apart from the solver on purpose: a reference that computed its inputs
// with the solver's formulas would inherit the solver's mistakes, and the cross-check would agree
// with them. Where a formula is also in the solver, tests pin both to hand-computed numbers.
// Equation numbers are those of docs/physics.md.
#pragma once

#include <limits>

#include "demcheck/core/case.h"

namespace demcheck::parameterisation {

// A plate's radius and a plate's or fixed body's mass.
inline constexpr double infinity = std::numeric_limits<double>::infinity();

// ---- Effective values (physics.md sec. 1) ------------------------------------------------
// R = (1/r_i + 1/r_j)^-1; r_j = infinity (plate) gives R = r_i.
double effective_radius(double r_i, double r_j);
// M = (1/m_i + 1/m_j)^-1; m_j = infinity (plate, fixed body) gives M = m_i.
double effective_mass(double m_i, double m_j);
// E* = ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)^-1.
double effective_young(double young_i, double poisson_i, double young_j, double poisson_j);
// G* = (2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j)^-1 (Mindlin 1949: 1/G* = sum
// (2 - nu)/G with G = E/(2(1 + nu)); the paper's appendix prints 2(2 + nu)(1 - nu), a typo).
double effective_shear(double young_i, double poisson_i, double young_j, double poisson_j);

// ---- A pair's mixed coefficients (physics.md sec. 1 and 4) ---------------------------------
// Restitution, sliding, rolling and spinning friction: the smaller of the two materials' values
// (Chrono's rule).
struct MixedCoefficients {
  double restitution = 0.0;
  double friction = 0.0;
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;
};
MixedCoefficients mixed_coefficients(const Material& a, const Material& b);

// One material's cohesion law at the pair's R: constant C_1, DMT C_2 sqrt(R), Perko
// A S^2 / (48 Omega^2) R; 0 for none.
double cohesion_force(const Cohesion& cohesion, double effective_radius);
// A pair's cohesion force: the weaker of the two materials' laws, each evaluated at the pair's R.
// A bond is as strong as its weaker side; the rule is defined for any two laws (one of them none
// gives no cohesion), and equals the per-parameter minimum whenever both materials name the same
// law and differ in one parameter.
double pair_cohesion_force(const Material& a, const Material& b, double effective_radius);

// ---- Normal and tangential coefficients (physics.md sec. 2 and 3) -------------------------
// Hooke: k_n = 16/15 E* sqrt(R) (15 M v_c^2 / (16 E* sqrt(R)))^(1/5).
double hooke_stiffness(double effective_young, double effective_radius, double effective_mass,
                       double characteristic_velocity);
// Hooke: g_n = sqrt(4 M k_n / (1 + (pi / ln e)^2)); e = 1 gives 0, e -> 0 uses ln(eps) with eps
// the double machine epsilon (finite, near-critical damping).
double hooke_damping(double effective_mass, double normal_stiffness, double restitution);
// Hertz and Flores: k_n = 4/3 E* sqrt(R) (F = k_n delta^(3/2)).
double hertz_stiffness(double effective_young, double effective_radius);
// The Hertz-type damping factor -2 ln e / sqrt(ln^2 e + pi^2) sqrt(5/6) (Tsuji et al. 1992's
// form as Chrono writes it), e -> 0 through ln(eps) as above.
double hertz_damping_factor(double restitution);
// Hertz: g_n = factor(e) sqrt(3/2 M k_n), applied as g_n delta^(1/4) v_n.
double hertz_damping(double effective_mass, double normal_stiffness, double restitution);
// Mindlin: k_t = 8 G* sqrt(R) (applied as k_t delta^(1/2), i.e. 8 G* a with a = sqrt(R delta)).
double mindlin_stiffness(double effective_shear, double effective_radius);
// Mindlin: g_t = factor(e) sqrt(M k_t), applied as g_t delta^(1/4) v_t.
double mindlin_damping(double effective_mass, double tangential_stiffness, double restitution);

// ---- The restitution a normal law implies (the audit's common measure of normal damping) ----
// Hooke (physics.md eq. (16)): e = exp(-pi xi / sqrt(1 - xi^2)), xi = g_n / sqrt(4 M k_n); 0 for xi >= 1.
double hooke_restitution(double effective_mass, double normal_stiffness, double normal_damping);
// Hertz: the e whose g_n of eqs. (18)-(19) is `normal_damping`: beta = g_n / sqrt(5 M K)
// (h(e) sqrt(3/2) = 2 sqrt(5/6) sqrt(3/2) beta = sqrt(5) beta), ln e = -pi beta / sqrt(1 - beta^2);
// 0 for beta >= 1.
double hertz_restitution(double effective_mass, double normal_stiffness, double normal_damping);
// Flores: the e of eq. (21) whose factor 8/5 K (1 - e)/e is `damping_factor`: e = 1 / (1 + 5 f / (8 K)).
double flores_restitution(double normal_stiffness, double damping_factor);

// The pair's contact stiffness values that fix a static overlap.
struct PairStiffness {
  double effective_young = 0.0;          // E* [Pa]
  double effective_radius = 0.0;         // R [m]
  double effective_mass = 0.0;           // M [kg] (Hooke k_n only)
  double characteristic_velocity = 1.0;  // v_c [m/s] (Hooke k_n only)
};
// The normal stiffness k_n of `model`.
double normal_stiffness(NormalModel model, const PairStiffness& pair);
// Static overlap under a steady compressive load F (damping and cohesion play no part at rest):
// Hooke d = F / k_n; Hertz and Flores d = (F / k_n)^(2/3).
double static_overlap(NormalModel model, double load, const PairStiffness& pair);
// Against a flat plate, the contact radius r_c = sqrt(2 r d - d^2) (physics.md eq. (54)).
double flat_contact_radius(double radius, double overlap);
// Two spheres (physics.md eq. (53)): r_c = sqrt(r_i^2 - x_c^2), x_c = (r_i^2 - r_j^2)/(2 D) + D/2, with
// D = r_i + r_j - d the distance of the centres; r_c^2 clamped at 0.
double sphere_contact_radius(double radius_i, double radius_j, double overlap);

// ---- The pair of two bodies of a Case ----------------------------------------------------
// A plate has infinite radius; a plate or a body that forces do not move (fixed, prescribed) has
// infinite mass; a box's contact radius is its corner radius.
double contact_radius_of(const BodySpec& b);
double response_mass_of(const BodySpec& b);

struct Pair {
  double effective_young = 0.0;   // E*
  double effective_shear = 0.0;   // G*
  double effective_radius = 0.0;  // R
  double effective_mass = 0.0;    // M (two immovable bodies: the first body's mass)
  MixedCoefficients mixed;
  double cohesion_force = 0.0;    // F_c (pair_cohesion_force)
};
// Throws std::invalid_argument naming the body when its material is not in the case.
Pair pair_of(const Case& c, const BodySpec& i, const BodySpec& j);

}  // namespace demcheck::parameterisation
