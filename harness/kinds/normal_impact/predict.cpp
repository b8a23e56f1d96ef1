#include <cmath>

#include "demcheck/analytic/case_values.h"
#include "normal_impact.h"

namespace demcheck::kinds::normal_impact {

using namespace analytic;

// docs/physics.md sec. 7.3: Hooke and Hertz return the input e; Flores the e' of its own law
// (eq. (71a)); the elastic Hertz contact (e = 1) also has its duration and largest overlap in closed
// form.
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
  if (c.model != NormalModel::hertz || p.restitution != 1.0) return out;
  if (impact_speed <= 0.0) return out;
  out["contact_time"] = {
      hertz_contact_time(p.effective_mass, p.effective_radius, p.effective_young, impact_speed),
      "Hertz contact time 2.8682657 (M^2/(R E*^2 v))^(1/5) (physics.md eq. (71)), k_n of physics.md eq. (17)"};
  out["max_overlap"] = {
      hertz_max_overlap(p.effective_mass, p.effective_radius, p.effective_young, impact_speed),
      "Hertz (15 M v^2 / (16 E* sqrt(R)))^(2/5), k_n of physics.md eq. (17)"};
  return out;
}

}  // namespace demcheck::kinds::normal_impact
