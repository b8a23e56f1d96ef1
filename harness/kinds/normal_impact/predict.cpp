#include <cmath>

#include <algorithm>

#include "demcheck/analytic/case_values.h"
#include "demcheck/parameterisation/parameterisation.h"
#include "normal_impact.h"

namespace demcheck::kinds::normal_impact {

using namespace analytic;

// docs/physics.md sec. 7.3: Hooke and Hertz return the input e; Flores the e' of its own law
// (eq. (71a)). The Hooke contact at any e (the damped linear oscillator), and the elastic Hertz contact
// (e = 1), also have their duration and largest overlap in closed form.
Expectations predict(const Case& c) {
  const BodySpec& i = moving_body(c);
  const BodySpec& j = partner_of(c, i);
  const Pair p = pair_of(c, i, j);
  // Relative impact speed along the line of centres (or the plate normal).
  const Vec3 line = j.shape == Shape::plate ? j.normal.normalized()
                                            : Vec3((j.position - i.position).normalized());
  const double impact_speed = std::abs((i.velocity - j.velocity).dot(line));
  Expectations out;
  if (c.model == NormalModel::flores) {
    if (impact_speed > 0.0)
      out["e_out"] = {flores_restitution(p.restitution, impact_speed, c.characteristic_velocity),
                      "e' of the Flores law, integrated (physics.md eq. (71a)); below e = 0.8 it is less than e by "
                      "design (Flores et al. 2011)"};
    return out;
  }
  out["e_out"] = {p.restitution, "e' = e (physics.md eq. (68), sec. 7.3)"};
  if (impact_speed <= 0.0) return out;
  if (c.model == NormalModel::hooke) {
    // The damped linear contact (eqs. (58), (71b)), when it ends within the run: the bodies touch after
    // gap / v and part t_c later (the observables need a frame after that).
    const double k_n = parameterisation::normal_stiffness(c.model, stiffness_of(c, p));
    const double g_n = parameterisation::hooke_damping(p.effective_mass, k_n, p.restitution);
    const double gap = j.shape == Shape::plate ? (i.position - j.position).dot(j.normal.normalized()) - i.radius
                                               : (j.position - i.position).norm() - i.radius - j.radius;
    const double t_c = hooke_contact_time(p.effective_mass, k_n, g_n);
    if (!(std::max(gap, 0.0) / impact_speed + t_c + c.record_every * c.dt < c.duration)) return out;
    out["contact_time"] = {t_c, "Hooke t_c = pi sqrt(M / (k_n (1 - xi^2))) (physics.md eq. (58))"};
    out["max_overlap"] = {hooke_max_overlap(p.effective_mass, k_n, g_n, impact_speed),
                          "Hooke (v / w_n) exp(-xi / sqrt(1 - xi^2) atan(sqrt(1 - xi^2) / xi)) (physics.md eq. (71b))"};
    return out;
  }
  if (c.model != NormalModel::hertz || p.restitution != 1.0) return out;
  out["contact_time"] = {
      hertz_contact_time(p.effective_mass, p.effective_radius, p.effective_young, impact_speed),
      "Hertz contact time 2.8682657 (M^2/(R E*^2 v))^(1/5) (physics.md eq. (71)), k_n of physics.md eq. (17)"};
  out["max_overlap"] = {
      hertz_max_overlap(p.effective_mass, p.effective_radius, p.effective_young, impact_speed),
      "Hertz (15 M v^2 / (16 E* sqrt(R)))^(2/5), k_n of physics.md eq. (17)"};
  out["max_normal_force"] = {
      hertz_max_force(p.effective_radius, p.effective_young, out["max_overlap"].value),
      "Hertz 4/3 E* sqrt(R) delta_max^(3/2) at the largest overlap (physics.md eq. (69a))"};
  return out;
}

}  // namespace demcheck::kinds::normal_impact
