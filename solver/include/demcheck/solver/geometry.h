// Contact geometry, computed once per contact point per step (SPEC section 1) and passed by const
// reference to every force law. Nothing downstream recomputes overlap, normal or relative velocity.
#pragma once

#include <limits>

#include "demcheck/solver/types.h"

namespace demcheck::solver {

struct ContactGeometry {
  Vec3 normal = Vec3::UnitZ();     // n, unit, from body i to body j
  double overlap = 0.0;            // delta_n > 0 while in contact [m]
  Vec3 arm_i = Vec3::Zero();       // from i's centre to the contact point [m]
  Vec3 arm_j = Vec3::Zero();       // from j's centre to the contact point [m]
  Vec3 relative_velocity = Vec3::Zero();    // v = (v_j + w_j x arm_j) - (v_i + w_i x arm_i)
  double normal_speed = 0.0;       // v . n (negative while approaching) [m/s]
  Vec3 tangential_velocity = Vec3::Zero();  // v_t = v - (v . n) n
  double radius_i = 0.0;           // r_i (sphere radius; a box corner's curvature radius)
  double radius_j = 0.0;           // r_j (infinite for a plate)
  bool j_is_plate = false;
};

// The kinematic state of one body as the geometry needs it.
struct BodyKinematics {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

// Fills relative velocity and its normal and tangential parts from the arms already set.
inline void set_relative_velocity(ContactGeometry& g, const BodyKinematics& i, const BodyKinematics& j) {
  const Vec3 point_velocity_i = i.velocity + i.angular_velocity.cross(g.arm_i);
  const Vec3 point_velocity_j = j.velocity + j.angular_velocity.cross(g.arm_j);
  g.relative_velocity = point_velocity_j - point_velocity_i;
  g.normal_speed = g.relative_velocity.dot(g.normal);
  g.tangential_velocity = g.relative_velocity - g.normal_speed * g.normal;
}

// Sphere i against sphere j: delta_n = r_i + r_j - |x_j - x_i|, n = (x_j - x_i)/|x_j - x_i|.
// The contact point lies on each sphere's surface along n (lever arms r_i n and -r_j n, as in the
// paper's relative velocity P-eq chono_u).
// Note on P-eq chono_u: the paper prints "- r_i (n x w_i)"; the velocity of i's surface point
// x_i + r_i n is v_i + w_i x (r_i n) = v_i - r_i (n x w_i), so v_j - v_i carries "+ r_i (n x w_i)".
// We compute point velocities directly, which has the physically right sign.
inline ContactGeometry sphere_sphere(const BodyKinematics& i, double radius_i, const BodyKinematics& j,
                                     double radius_j) {
  ContactGeometry g;
  const Vec3 centre_to_centre = j.position - i.position;
  const double distance = centre_to_centre.norm();
  g.normal = distance > 0.0 ? Vec3(centre_to_centre / distance) : Vec3::UnitZ();
  g.overlap = radius_i + radius_j - distance;
  g.arm_i = radius_i * g.normal;
  g.arm_j = -radius_j * g.normal;
  g.radius_i = radius_i;
  g.radius_j = radius_j;
  set_relative_velocity(g, i, j);
  return g;
}

// Sphere i against plate j (point p, outward unit normal m): delta_n = r_i - (x_i - p) . m,
// n = -m (from the sphere into the plate). The plate's arm is measured from the plate's point p.
inline ContactGeometry sphere_plate(const BodyKinematics& i, double radius_i, const BodyKinematics& plate,
                                    const Vec3& plate_normal) {
  ContactGeometry g;
  g.normal = -plate_normal;
  g.overlap = radius_i - (i.position - plate.position).dot(plate_normal);
  g.arm_i = radius_i * g.normal;
  g.arm_j = (i.position + g.arm_i) - plate.position;
  g.radius_i = radius_i;
  g.radius_j = std::numeric_limits<double>::infinity();
  g.j_is_plate = true;
  set_relative_velocity(g, i, plate);
  return g;
}

// A box corner c (world position) of body i against plate j: delta_n = -(c - p) . m, n = -m.
// A sharp corner has no Hertz radius; the box's `corner_radius` is the curvature radius the
// contact laws use (Chrono uses a default effective curvature radius for such contacts).
inline ContactGeometry corner_plate(const BodyKinematics& box, const Vec3& corner, double corner_radius,
                                    const BodyKinematics& plate, const Vec3& plate_normal) {
  ContactGeometry g;
  g.normal = -plate_normal;
  g.overlap = -(corner - plate.position).dot(plate_normal);
  g.arm_i = corner - box.position;
  g.arm_j = corner - plate.position;
  g.radius_i = corner_radius;
  g.radius_j = std::numeric_limits<double>::infinity();
  g.j_is_plate = true;
  set_relative_velocity(g, box, plate);
  return g;
}

}  // namespace demcheck::solver
