#include <algorithm>
#include <cmath>

#include "demcheck/analytic/case_values.h"
#include "spinning.h"

namespace demcheck::kinds::spinning {

using namespace analytic;

// docs/physics.md sec. 7.7, eqs. 84-85: the static overlap under m g sets the contact radius, and so
// the constant spinning torque. The sphere rests on a plate (eq. (54)) or on a sphere below it that
// does not move (eq. (53)); the spin is about the contact normal.
Expectations predict(const Case& c) {
  const BodySpec& sphere = moving_body(c);
  const BodySpec& partner = partner_of(c, sphere);
  const Pair p = pair_of(c, sphere, partner);
  if (p.cohesion_force != 0.0) return {};
  const bool on_plate = partner.shape == Shape::plate;
  const Vec3 normal = on_plate ? partner.normal.normalized() : Vec3((sphere.position - partner.position).normalized());
  const double normal_force = sphere.mass * gravity_of(c);
  const double overlap = static_overlap(c.model, normal_force, stiffness_of(c, p));
  const double contact_radius = on_plate ? flat_contact_radius(sphere.radius, overlap)
                                         : sphere_contact_radius(sphere.radius, partner.radius, overlap);
  const double torque = spinning_torque(p.spinning_friction, contact_radius, normal_force);
  const double spin = std::abs(sphere.angular_velocity.dot(normal));
  const double inertia = solid_sphere_inertia(sphere.mass, sphere.radius);
  const std::string radius_note = on_plate ? "r_c = sqrt(2 r d - d^2) (physics.md eqs. (52), (54))"
                                           : "r_c = sqrt(r_i^2 - x_c^2) of two spheres (physics.md eqs. (52), (53))";
  return {{"static_overlap", {overlap, "static overlap under m g, k_n of physics.md sec. 2"}},
          {"spin_torque_mean", {torque, "mu_t r_c m g, " + radius_note}},
          {"spin_stop_time",
           {spin_stop_time(inertia, spin - std::min(c.observe.stop_spin, spin), torque),
            "I (w0 - w_s) / (mu_t r_c m g), w_s = observe.stop_spin (physics.md eqs. (85), (85a))"}},
          // The model's torque is constant while the sphere spins: zero relative spread.
          {"spin_torque_spread", {0.0, "constant M_t while spinning (Sunday et al. 2020, sec. 4.1.7)"}}};
}

}  // namespace demcheck::kinds::spinning
