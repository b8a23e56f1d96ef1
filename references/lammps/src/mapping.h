// How one contact of a Case maps onto pair_style granular / fix wall/gran granular coefficients.
// The table (docs/references/lammps.md says the same):
//
// | ours                         | LAMMPS (workaround)                              | naive                         |
// |------------------------------|--------------------------------------------------|-------------------------------|
// | hooke k_n, g_n (physics.md eqs. (14)-(15))      | hooke k_n g_n damping velocity                   | same (no trap)                |
// | hooke k_t = k_n, g_t = g_n   | tangential linear_history k_n 1.0 mu             | same                          |
// | hertz k_n = 4/3 E* sqrt(R)   | hertz 4/3E* (F = kn a delta, a = sqrt(R delta))  | hertz/material E e nu         |
// | hertz g_n (physics.md eq. (19))           | damping tsuji with tsuji_coefficient(e)          | damping tsuji with e          |
// | mindlin k_t = 8 G* sqrt(R)   | tangential mindlin 8G* sqrt(kt/(1.5kn)) mu       | mindlin NULL 1.0 mu           |
// | rolling mu_r r_i |F_n|       | rolling sds k_r g_r mu_r r_i/R_eff               | same                          |
// | spinning mu_t r_c |F_n|      | twisting sds k_tw g_tw mu_t r_c(static overlap)  | twisting marshall             |
// | no_tension                   | limit_damping                                    | same                          |
// | flores, cohesion, box        | no counterpart: unavailable                      |                               |
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/given.h"
#include "demcheck/lammps/lammps.h"

namespace demcheck::lammps::detail {

constexpr double kPi = 3.14159265358979323846;

// Tsuji et al. 1992 fit used by LAMMPS's `damping tsuji` (pair_granular.cpp, coeff()):
// alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6.
double tsuji_polynomial(double x);

// Our Hertz damping g_n delta^(1/4) equals alpha sqrt(M kn a) with kn = 4/3 E*, a = sqrt(R delta) when
// alpha = sqrt(5) (-ln e) / sqrt(pi^2 + ln^2 e) (physics.md eq. (97); e -> 0 uses ln(eps) as the solver).
double hertz_alpha(double restitution);

// The argument x with tsuji_polynomial(x) = hertz_alpha(e) (bisection; x < 0 for small e, x > 1 can
// occur near e = 1 since the fit leaves alpha(1) = 3e-4 > 0).
double tsuji_coefficient(double restitution);

// The other side of a contact: a sphere body or a plate (the wall).
struct ContactSide {
  const BodySpec* body = nullptr;
  bool plate = false;
};

// The numbers of one contact's coefficient text, as written (contact_coefficients formats them).
struct DeckCoefficients {
  NormalModel model = NormalModel::hooke;
  bool material = false;           // hertz/material E e nu (naive): LAMMPS derives kn, kt itself
  double kn = 0.0;                 // hooke k_n [N/m] | hertz kn [N/m^2] (F = kn a delta, a = sqrt(R delta))
  double damping = 0.0;            // hooke g_n [N s/m] | the tsuji argument x (alpha = tsuji_polynomial(x))
  double kt = 0.0;                 // linear_history k_t [N/m] | mindlin k_t [N/m^2] (F_t = kt a delta_t)
  double xgammat = 1.0;            // g_t = xgammat times the normal damping prefactor
  double mu = 0.0;                 // the Coulomb friction coefficient
  double young = 0.0, restitution = 0.0, poisson = 0.0;  // hertz/material
  bool rolling = false;
  double rolling_k = 0.0, rolling_g = 0.0, rolling_mu = 0.0;  // rolling sds (mu_roll: torque R_eff mu_roll |F_n|)
  bool twisting = false, marshall = false;
  double twisting_k = 0.0, twisting_g = 0.0, twisting_mu = 0.0;  // twisting sds (mu_tw a length [m])
  bool limit_damping = false;
};
DeckCoefficients deck_coefficients(const Case& c, const BodySpec& body_i, const BodySpec& other, bool other_is_plate,
                                   Mapping mapping);

// The coefficient text after `pair_coeff I J` or `wall/gran granular` for body i against `other`.
std::string contact_coefficients(const Case& c, const BodySpec& body_i, const BodySpec& other, bool other_is_plate,
                                 Mapping mapping);

// What these coefficients give LAMMPS (29 Sep 2021) for the contact `contact`, each parameter
// under its keyword and normalised to the common definitions of given.h, with LAMMPS's own
// derivations (docs/references/lammps.md, "What LAMMPS is given"): F = kn a delta with
// a = sqrt(R delta), so K = kn sqrt(R); tsuji damping alpha sqrt(M kn a), so g_n = alpha sqrt(M K);
// hertz/material kn = 4/3 E / (2 (1 - nu^2)) between two atoms, 4/3 E / (2 (1 - nu)) on a wall;
// mindlin NULL k_t = 8 G* (two atoms, G* = E / (4 (2 - nu)(1 + nu))), E/4 (2 - nu)(1 + nu) on a wall.
std::vector<GivenParameter> given_parameters(const Case& c, const BodySpec& body_i, const BodySpec& other,
                                             bool other_is_plate, Mapping mapping, const std::string& contact);

// The flat-plate contact radius sqrt(2 r d - d^2) at the static overlap under the body's weight
// (physics.md sec. 5.3 and 7.7): the twisting sds limit mu_tw = mu_t r_c is a constant length in LAMMPS.
double static_contact_radius(const Case& c, const BodySpec& body, const BodySpec& plate);

}  // namespace demcheck::lammps::detail
