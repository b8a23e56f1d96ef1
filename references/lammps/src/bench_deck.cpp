// The benchmark deck: many equal spheres in a box of six granular walls (fix wall/gran granular),
// pair_style granular with the workaround mapping's coefficients, thermo rows of the kinetic energy
// and the mean contact count.
#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

#include "demcheck/lammps/bench.h"
#include "mapping.h"

namespace demcheck::lammps {

namespace {

constexpr double kPi = detail::kPi;
// Default skin: a tenth of the diameter, rebuilt whenever an atom moved half of it (check yes).
// LAMMPS's SI default (1 mm with delayed rebuilds) is a whole bead here and misses contacts.
constexpr double kSkinPerDiameter = 0.1;
// The simulation box (`boundary f f f`) extends this many diameters beyond the walls, so that no
// atom pressed into a wall leaves it ("Lost atoms").
constexpr double kDomainMarginDiameters = 1.0;
// Thermo columns the log parser looks up by name (bench_run.cpp).
constexpr const char* kThermoColumns = "step atoms c_translational c_rotational c_contacts";

// Shortest text that reads back to the same double.
std::string g17(double v) { return fmt::format("{}", v); }

// The volume of a sphere, 4/3 pi r^3.
double sphere_volume(double radius) { return 4.0 / 3.0 * kPi * radius * radius * radius; }

double diameter(const ManySpheres& m) { return 2.0 * m.radius; }

void check_spheres(const ManySpheres& m) {
  auto reject = [](const std::string& why) { throw std::invalid_argument("many-spheres deck: " + why); };
  if (m.positions.empty()) reject("no spheres");
  if (!(m.radius > 0.0)) reject("radius must be > 0");
  if (!(m.density > 0.0)) reject("density must be > 0");
  if (!(m.dt > 0.0)) reject("dt must be > 0");
  if (m.steps < 0) reject("steps must be >= 0");
  if (m.thermo_every <= 0) reject("thermo_every must be > 0");
  if (m.skin < 0.0) reject("skin must be >= 0");
  if (!(m.box_hi.array() > m.box_lo.array()).all()) reject("box_hi must exceed box_lo on every axis");
  if (m.model == NormalModel::flores) reject("LAMMPS has no Flores hysteretic damping");
  if (m.material.cohesion.model != CohesionModel::none) reject("cohesion is not mapped for the benchmark");
  // contact_coefficients maps twisting sds onto a plate only (its limit is a static contact radius).
  if (m.material.spinning_friction > 0.0) reject("spinning friction between spheres is not mapped (twisting sds)");
  for (std::size_t k = 0; k < m.positions.size(); ++k)
    if (!(m.positions[k].array() > m.box_lo.array()).all() || !(m.positions[k].array() < m.box_hi.array()).all())
      reject(fmt::format("sphere {} at ({}, {}, {}) is outside the box", k, m.positions[k].x(), m.positions[k].y(),
                         m.positions[k].z()));
}

}  // namespace

Case many_spheres_case(const ManySpheres& m) {
  check_spheres(m);
  Case c;
  c.test = "many_spheres";
  c.label = "bench";
  c.model = m.model;
  c.dt = m.dt;
  c.gravity = m.gravity;
  c.characteristic_velocity = m.characteristic_velocity;
  c.no_tension = m.no_tension;
  c.coulomb_reset = CoulombReset::spring_and_dashpot;  // what LAMMPS does (bench.h)
  Material bead = m.material;
  bead.name = "bead";
  c.materials["bead"] = bead;
  BodySpec sphere;
  sphere.shape = Shape::sphere;
  sphere.material = "bead";
  sphere.radius = m.radius;
  sphere.mass = m.density * sphere_volume(m.radius);
  BodySpec other = sphere;
  sphere.name = "sphere_1";
  other.name = "sphere_2";
  BodySpec wall;
  wall.name = "wall";
  wall.shape = Shape::plate;
  wall.material = "bead";
  wall.normal = Vec3::UnitZ();
  c.bodies = {sphere, other, wall};
  return c;
}

std::string make_many_spheres_data(const ManySpheres& m) {
  check_spheres(m);
  const double margin = kDomainMarginDiameters * diameter(m);
  const Vec3 lo = m.box_lo.array() - margin, hi = m.box_hi.array() + margin;
  std::ostringstream data;
  data << fmt::format("# demcheck many-spheres benchmark: {} spheres; generated, do not edit\n\n", m.positions.size());
  data << fmt::format("{} atoms\n1 atom types\n\n", m.positions.size());
  data << fmt::format("{} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n\n", g17(lo.x()), g17(hi.x()), g17(lo.y()),
                      g17(hi.y()), g17(lo.z()), g17(hi.z()));
  // atom_style sphere: atom-ID atom-type diameter density x y z (mass = density 4/3 pi r^3).
  data << "Atoms # sphere\n\n";
  for (std::size_t k = 0; k < m.positions.size(); ++k) {
    const Vec3& x = m.positions[k];
    data << fmt::format("{} 1 {} {} {} {} {}\n", k + 1, g17(diameter(m)), g17(m.density), g17(x.x()), g17(x.y()),
                        g17(x.z()));
  }
  return data.str();
}

std::string make_many_spheres_deck(const ManySpheres& m) {
  const Case c = many_spheres_case(m);
  const BodySpec& sphere = c.bodies[0];
  const std::string pair = detail::contact_coefficients(c, sphere, c.bodies[1], false, Mapping::workaround);
  const std::string wall = detail::contact_coefficients(c, sphere, c.bodies[2], true, Mapping::workaround);
  const double skin = m.skin > 0.0 ? m.skin : kSkinPerDiameter * diameter(m);

  std::ostringstream deck;
  deck << fmt::format("# demcheck many-spheres benchmark: {} spheres, model {}, mapping workaround; generated, do not edit\n",
                      m.positions.size(), to_string(m.model));
  deck << "units si\natom_style sphere\nboundary f f f\nnewton off\ncomm_modify vel yes\n";
  deck << "read_data spheres.data\n";
  deck << fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes\n", g17(skin));
  deck << "pair_style granular\n";
  deck << fmt::format("pair_coeff 1 1 {}\n", pair);
  // One fix per axis: `xplane lo hi` is a wall at each face (fix wall/gran takes one wallstyle).
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    deck << fmt::format("fix wall_{0} all wall/gran granular {1} {0}plane {2} {3}\n", axes[a], wall, g17(m.box_lo[a]),
                        g17(m.box_hi[a]));
  deck << "fix integrate all nve/sphere\n";
  if (m.gravity.norm() > 0.0) {
    const Vec3 direction = m.gravity.normalized();
    deck << fmt::format("fix gravity all gravity {} vector {} {} {}\n", g17(m.gravity.norm()), g17(direction.x()),
                        g17(direction.y()), g17(direction.z()));
  }
  deck << fmt::format("timestep {}\n", g17(m.dt));
  // Totals, not per-atom values: compute ke and erotate/sphere are extensive, and thermo divides
  // extensive values by the atom count when norm is yes (the default of units lj, not of si).
  deck << "compute translational all ke\ncompute rotational all erotate/sphere\n";
  deck << "compute contact all contact/atom\ncompute contacts all reduce ave c_contact\n";
  deck << fmt::format("thermo_style custom {}\n", kThermoColumns);
  deck << "thermo_modify norm no format float %.17g\n";
  deck << fmt::format("thermo {}\n", m.thermo_every);
  deck << fmt::format("run {}\n", m.steps);
  return deck.str();
}

}  // namespace demcheck::lammps
