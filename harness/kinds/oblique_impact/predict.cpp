#include <cmath>
#include <limits>
#include <numbers>

#include "demcheck/analytic/case_values.h"
#include "oblique_impact.h"

namespace demcheck::kinds::oblique_impact {

using namespace analytic;

namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;
// Two sweep cases share a threshold angle if their angles agree to this relative width.
constexpr double same_threshold_relative = 1e-12;

// Impact angle from the plate normal and the normal speed of the moving body.
struct Impact { double angle, normal_speed; };

Impact impact_of(const BodySpec& moving, const BodySpec& plate) {
  const Vec3 n = plate.normal.normalized();
  const double v_n = moving.velocity.dot(n);
  const double v_t = (moving.velocity - v_n * n).norm();
  return {std::atan2(v_t, std::abs(v_n)), std::abs(v_n)};
}

}  // namespace

// docs/physics.md sec. 7.4, eqs. 74-75, in the full-sliding regime phi >= phi_th only.
Expectations predict(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const BodySpec& plate = plate_of(c);
  const Pair p = pair_of(c, sphere, plate);
  const Impact impact = impact_of(sphere, plate);
  Expectations out;
  if (impact.angle < threshold_angle(p.friction, p.restitution)) return out;
  out["omega_out"] = {spin_after(p.friction, p.restitution, impact.normal_speed, sphere.radius),
                      "|w'| = 5/2 mu (1+e) v_n / r (physics.md eq. (74)), phi >= phi_th"};
  out["e_t"] = {tangential_restitution(p.friction, p.restitution, impact.angle),
                "e_t = 1 - mu (1+e) / tan(phi) (physics.md eq. (75)), phi >= phi_th"};
  // Signed (physics.md eq. (76a)): friction spins the sphere forward and slows it along t0.
  out["omega_out_signed"] = {out["omega_out"].value, "w' . (n x t0) = +5/2 mu (1+e) v_n / r (physics.md eqs. (74), (76a))"};
  out["v_t_out"] = {out["e_t"].value * impact.normal_speed * std::tan(impact.angle),
                    "v' . t0 = e_t v_n tan(phi) (physics.md eqs. (75), (76a))"};
  return out;
}

// docs/physics.md sec. 7.4, eq. 73. The onset of full sliding and the saturation of omega' are
// reported beside the rigid-body threshold angle (a compliant contact reaches them earlier).
Expectations predict_sweep(const std::vector<Case>& cases_of_one_model) {
  double angle = std::numeric_limits<double>::quiet_NaN();
  for (const Case& c : cases_of_one_model) {
    const BodySpec& sphere = moving_body(c);
    const Pair p = pair_of(c, sphere, plate_of(c));
    const double this_angle = threshold_angle(p.friction, p.restitution);
    if (std::isnan(angle)) angle = this_angle;
    if (std::abs(this_angle - angle) > same_threshold_relative * angle) return {};
  }
  if (std::isnan(angle)) return {};
  const Expectation threshold{angle * degrees_per_radian,
                              "rigid-body threshold phi_th = atan(7/2 mu (1+e)) (physics.md eq. (73)), rigid limit; a "
                              "compliant tangential spring reaches full sliding earlier (physics.md sec. 7.4)"};
  return {{"onset_full_sliding_deg", threshold}, {"omega_saturation_deg", threshold}};
}

}  // namespace demcheck::kinds::oblique_impact
