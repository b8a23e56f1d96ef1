// Contact geometry, computed once per contact point per step (physics.md sec. 1) and passed by const
// reference to every force law. Nothing downstream recomputes overlap, normal or relative velocity.
#pragma once

#include <limits>
#include <type_traits>

#include "demcheck/solver/lanes.h"
#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

// T is the lane type (lanes.h): double for one contact, Pack<W> for W contacts of one kind.
template <class T>
struct ContactGeometryOf {
  Vec3Of<T> normal = lanes::unit_z<T>();  // n, unit, from body i to body j
  T overlap = T(0.0);                     // delta_n > 0 while in contact [m]
  Vec3Of<T> arm_i = lanes::zero<T>();     // from i's centre to the contact point [m]
  Vec3Of<T> arm_j = lanes::zero<T>();     // from j's centre to the contact point [m]
  Vec3Of<T> relative_velocity = lanes::zero<T>();    // v = (v_j + w_j x arm_j) - (v_i + w_i x arm_i)
  T normal_speed = T(0.0);                // v . n (negative while approaching) [m/s]
  Vec3Of<T> tangential_velocity = lanes::zero<T>();  // v_t = v - (v . n) n
  T radius_i = T(0.0);                    // r_i (sphere radius; a box corner's curvature radius)
  T radius_j = T(0.0);                    // r_j (infinite for a plate)
  bool j_is_plate = false;                // the same for every lane
};
using ContactGeometry = ContactGeometryOf<double>;

// The kinematic state of one body as the geometry needs it.
template <class T>
struct BodyKinematicsOf {
  Vec3Of<T> position = lanes::zero<T>();
  Vec3Of<T> velocity = lanes::zero<T>();
  Vec3Of<T> angular_velocity = lanes::zero<T>();
};
using BodyKinematics = BodyKinematicsOf<double>;

// Fills relative velocity and its normal and tangential parts from the arms already set.
template <class T>
void set_relative_velocity(ContactGeometryOf<T>& g, const BodyKinematicsOf<T>& i, const BodyKinematicsOf<T>& j) {
  const Vec3Of<T> point_velocity_i = i.velocity + lanes::cross(i.angular_velocity, g.arm_i);
  const Vec3Of<T> point_velocity_j = j.velocity + lanes::cross(j.angular_velocity, g.arm_j);
  g.relative_velocity = point_velocity_j - point_velocity_i;
  g.normal_speed = lanes::dot(g.relative_velocity, g.normal);
  g.tangential_velocity = g.relative_velocity - g.normal_speed * g.normal;
}

// Sphere i against sphere j: delta_n = r_i + r_j - |x_j - x_i|, n = (x_j - x_i)/|x_j - x_i|.
// The contact point lies on each sphere's surface along n (lever arms r_i n and -r_j n, as in the
// paper's relative velocity, physics.md eq. (5)).
// Note on the paper's eq. 4 (physics.md eq. (5)): the paper prints "- r_i (n x w_i)"; the velocity of i's surface point
// x_i + r_i n is v_i + w_i x (r_i n) = v_i - r_i (n x w_i), so v_j - v_i carries "+ r_i (n x w_i)".
// We compute point velocities directly, which has the physically right sign.
template <class T>
ContactGeometryOf<T> sphere_sphere(const BodyKinematicsOf<T>& i, std::type_identity_t<T> radius_i,
                                   const BodyKinematicsOf<T>& j, std::type_identity_t<T> radius_j) {
  ContactGeometryOf<T> g;
  const Vec3Of<T> centre_to_centre = j.position - i.position;
  const T distance = lanes::norm(centre_to_centre);
  // one division, three products (a vector over a scalar would divide three times)
  g.normal = lanes::select(distance > T(0.0), Vec3Of<T>(centre_to_centre * (T(1.0) / distance)), lanes::unit_z<T>());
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
template <class T>
ContactGeometryOf<T> sphere_plate(const BodyKinematicsOf<T>& i, std::type_identity_t<T> radius_i,
                                  const BodyKinematicsOf<T>& plate, const Vec3Of<T>& plate_normal) {
  ContactGeometryOf<T> g;
  g.normal = -plate_normal;
  g.overlap = radius_i - lanes::dot(Vec3Of<T>(i.position - plate.position), plate_normal);
  g.arm_i = radius_i * g.normal;
  g.arm_j = Vec3Of<T>(i.position + g.arm_i) - plate.position;
  g.radius_i = radius_i;
  g.radius_j = T(std::numeric_limits<double>::infinity());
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
  g.overlap = -lanes::dot(corner - plate.position, plate_normal);
  g.arm_i = corner - box.position;
  g.arm_j = corner - plate.position;
  g.radius_i = corner_radius;
  g.radius_j = std::numeric_limits<double>::infinity();
  g.j_is_plate = true;
  set_relative_velocity(g, box, plate);
  return g;
}

}  // namespace demcheck::solver
