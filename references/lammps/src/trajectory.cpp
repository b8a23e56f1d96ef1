// From LAMMPS dump frames back to our Trajectory (the conventions every code's trajectory follows, core/trajectory.h).
//
// What LAMMPS reports and what is derived here:
// - bodies: x, v, omega, f, torque straight from `dump custom` (minus the case's offset along y).
// - sphere-plate contacts: fix wall/gran's `contacts` array gives the contact flag and the force on
//   the sphere F. The normal n (sphere -> plate) is -z; overlap = r - (z - z_wall). Force on the plate
//   -F is split into its n and tangential parts. Rolling and twisting torques are not reported: with
//   the plate as the sphere's only contact, the twisting torque is (tau . n) n and the rolling torque
//   tau_perp - arm x F_t with the lever arm r n: measured, test 4 gives omega' = 3.0000 rad/s above the
//   threshold, which needs arm r (an arm r - delta/2 would give ~0.5% less). With more than one
//   contact they are left zero (the
//   adapter refuses cases where that would hide a torque, see unavailable_reason).
// - sphere-sphere contacts: compute pair/local (force on the first atom) and the atoms' positions:
//   overlap r_i + r_j - |x_j - x_i|, n = (x_j - x_i)/|x_j - x_i|, force on j split along n.
// - sliding: LAMMPS does not report the Coulomb clip; it is set where |F_t| >= mu |F_n| (1 - 1e-6),
//   mu the pair's friction and F_n the total normal force (LAMMPS's Fncrit without cohesion).
#include <cmath>
#include <stdexcept>

#include "demcheck/lammps/lammps.h"
#include "demcheck/parameterisation/parameterisation.h"
#include "layout.h"

namespace demcheck::lammps {

namespace {

bool at_coulomb_limit(const Vec3& tangential, const Vec3& normal, double friction) {
  return tangential.norm() >= friction * normal.norm() * (1.0 - detail::kSlidingRelativeMargin);
}

}  // namespace

Trajectory to_trajectory(const std::vector<Case>& group, std::size_t case_index, Mapping mapping,
                         const std::vector<DumpFrame>& block_frames) {
  return detail::to_trajectory(group, case_index, detail::make_layout(group, mapping), block_frames);
}

Trajectory detail::to_trajectory(const std::vector<Case>& group, std::size_t case_index, const Layout& layout,
                                 const std::vector<DumpFrame>& block_frames) {
  const Case& c = group.at(case_index);
  const detail::Block* block = nullptr;
  std::size_t slot = 0;
  for (const detail::Block& b : layout.blocks)
    for (std::size_t s = 0; s < b.cases.size(); ++s)
      if (b.cases[s] == case_index) {
        block = &b;
        slot = s;
      }
  if (block == nullptr) throw std::logic_error("case not in the layout");
  const Vec3 offset = detail::case_offset(layout.spacing, slot);
  std::vector<int> atom_of_body(c.bodies.size(), 0);  // LAMMPS id, 0 = plate
  for (const AtomRef& a : block->atoms)
    if (a.case_index == case_index) atom_of_body[static_cast<std::size_t>(a.body)] = a.id;
  int plate = -1;
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (c.bodies[k].shape == Shape::plate) plate = static_cast<int>(k);
  auto friction = [&](int i, int j) {
    return parameterisation::mixed_coefficients(c.materials.at(c.bodies[i].material), c.materials.at(c.bodies[j].material)).friction;
  };

  Trajectory t;
  for (const BodySpec& b : c.bodies) t.body_names.push_back(b.name);
  for (const DumpFrame& df : block_frames) {
    auto row = [&](int id) -> const AtomRow& {
      const AtomRow& r = df.atoms.at(static_cast<std::size_t>(id - 1));
      if (r.id != id) throw std::runtime_error("dump frame does not list every atom in id order");
      return r;
    };
    Frame f;
    f.time = static_cast<double>(df.step) * c.dt;
    std::vector<int> contact_count(c.bodies.size(), 0);
    for (std::size_t k = 0; k < c.bodies.size(); ++k) {
      BodySample s;
      if (atom_of_body[k] == 0) {
        s.position = c.bodies[k].position;
      } else {
        const AtomRow& r = row(atom_of_body[k]);
        s = {r.position - offset, r.velocity, r.angular_velocity, r.force, r.torque};
      }
      f.bodies.push_back(s);
    }
    // Sphere pairs first, so that contact_count is complete for the torque split of wall contacts.
    for (const PairRow& p : df.pairs) {
      int bi = -1, bj = -1;
      for (std::size_t k = 0; k < c.bodies.size(); ++k) {
        if (atom_of_body[k] == p.atom_1) bi = static_cast<int>(k);
        if (atom_of_body[k] == p.atom_2) bj = static_cast<int>(k);
      }
      if (bi < 0 || bj < 0) continue;  // another case's atoms
      Vec3 on_j = -p.force_on_1;       // force on atom_2
      if (bi > bj) {
        std::swap(bi, bj);
        on_j = p.force_on_1;
      }
      const Vec3 between = f.bodies[bj].position - f.bodies[bi].position;
      const double overlap = c.bodies[bi].radius + c.bodies[bj].radius - between.norm();
      if (!(overlap > 0.0)) continue;
      ContactSample s;
      s.body_i = bi;
      s.body_j = bj;
      s.overlap = overlap;
      s.normal = between.normalized();
      s.normal_force = on_j.dot(s.normal) * s.normal;
      s.tangential_force = on_j - s.normal_force;
      s.sliding = at_coulomb_limit(s.tangential_force, s.normal_force, friction(bi, bj));
      ++contact_count[bi];
      ++contact_count[bj];
      f.contacts.push_back(s);
    }
    if (plate >= 0) {
      const double height = c.bodies[plate].position.z();
      for (std::size_t k = 0; k < c.bodies.size(); ++k) {
        if (atom_of_body[k] == 0) continue;
        const AtomRow& r = row(atom_of_body[k]);
        if (!r.wall_contact) continue;
        ContactSample s;
        s.body_i = static_cast<int>(k);
        s.body_j = plate;
        const double radius = c.bodies[k].radius;
        s.overlap = radius - (f.bodies[k].position.z() - height);
        s.normal = -Vec3::UnitZ();
        const Vec3 on_plate = -r.wall_force;
        s.normal_force = on_plate.dot(s.normal) * s.normal;
        s.tangential_force = on_plate - s.normal_force;
        s.sliding = at_coulomb_limit(s.tangential_force, s.normal_force, friction(s.body_i, plate)) && !r.stuck;
        if (contact_count[k] == 0) {
          const Vec3 torque = r.torque;
          s.spinning_torque = torque.dot(s.normal) * s.normal;
          const Vec3 arm = radius * s.normal;
          s.rolling_torque = torque - s.spinning_torque - arm.cross(Vec3(-s.tangential_force));
        }
        f.contacts.push_back(s);
      }
    }
    t.frames.push_back(std::move(f));
  }
  return t;
}

}  // namespace demcheck::lammps
