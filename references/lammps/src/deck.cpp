// The LAMMPS input deck of a group of cases (pair_style granular, fix wall/gran granular).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "demcheck/lammps/lammps.h"
#include "layout.h"
#include "mapping.h"

namespace demcheck::lammps {

namespace {

constexpr double kPi = detail::kPi;
constexpr double kSkinPerRadius = 0.1;
constexpr double kDomainMargin = 2.0;  // [m] around every body; `boundary m m m` grows it as needed
// Around a container's atoms and walls, in its largest bead diameters: a margin of metres around
// millimetre beads would ask LAMMPS for more atom-sorting bins than it allows. Without a container
// the margin is kDomainMargin, or this many diameters when that is less.
constexpr double kContainerMarginDiameters = 4.0;

// Shortest text that reads back to the same double.
std::string g17(double v) { return fmt::format("{}", v); }

std::string ids(const std::vector<int>& atoms) {
  std::string s;
  for (int a : atoms) s += fmt::format(" {}", a);
  return s;
}

// Per-atom columns of atoms_<b>.dump; parse_atom_dump reads them by name.
std::string atom_columns(const detail::Block& block, bool thinned) {
  std::string s = "id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz";
  for (std::size_t w = 0; w < block.walls.size(); ++w)
    s += fmt::format(" f_wall_{0}[1] f_wall_{0}[2] f_wall_{0}[3] f_wall_{0}[4]", w + 1);
  if (thinned)
    for (std::size_t w = 0; w < block.walls.size(); ++w) s += fmt::format(" f_stick_{}", w + 1);
  return s;
}

// Thinned frames: per wall, 1 at a step where the atom touches the +z wall below the Coulomb limit
// (|F_t| < mu |F_n| (1 - margin), the margin of trajectory.cpp), averaged by fix ave/atom over the
// kMinFrameEvery steps that end at each frame; 0 means it slid (or did not touch) at every one.
void stick_fixes(std::ostringstream& deck, const detail::Block& block) {
  for (std::size_t w = 0; w < block.walls.size(); ++w) {
    deck << fmt::format("variable stick_{0} atom \"f_wall_{0}[1]*(sqrt(f_wall_{0}[2]^2+f_wall_{0}[3]^2) < "
                        "{1}*abs(f_wall_{0}[4])*(1-{2}))\"\n",
                        w + 1, g17(block.walls[w].frictions.front()), detail::kSlidingRelativeMargin);
    deck << fmt::format("fix stick_{0} all ave/atom 1 {1} {1} v_stick_{0}\n", w + 1, detail::kMinFrameEvery);
  }
}

void write_block(std::ostringstream& deck, const std::vector<Case>& group, const detail::Layout& layout,
                 std::size_t b, Mapping mapping) {
  const detail::Block& block = layout.blocks[b];
  const Case& first = group[block.cases.front()];
  auto slot_of = [&](std::size_t case_index) {
    return static_cast<std::size_t>(std::find(block.cases.begin(), block.cases.end(), case_index) - block.cases.begin());
  };
  auto position = [&](const AtomRef& a) {
    const Case& c = group[a.case_index];
    return Vec3(c.bodies[a.body].position + detail::case_offset(layout.spacing, slot_of(a.case_index)));
  };
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const AtomRef& a : block.atoms) {
    lo = lo.cwiseMin(position(a));
    hi = hi.cwiseMax(position(a));
  }
  double smallest_radius = 1e300, largest_radius = 0.0;
  for (const AtomRef& a : block.atoms) {
    smallest_radius = std::min(smallest_radius, group[a.case_index].bodies[a.body].radius);
    largest_radius = std::max(largest_radius, group[a.case_index].bodies[a.body].radius);
  }
  for (const detail::ContainerWall& w : block.container) {
    const int axis = w.axis - 'x';
    lo[axis] = std::min(lo[axis], w.position);
    hi[axis] = std::max(hi[axis], w.position);
  }
  const double bead_margin = kContainerMarginDiameters * 2.0 * largest_radius;
  const double margin = !block.container.empty() ? bead_margin
                        : largest_radius > 0.0   ? std::min(kDomainMargin, bead_margin)
                                                 : kDomainMargin;
  lo.array() -= margin;
  hi.array() += margin;

  if (b > 0) deck << "\nclear\n";
  deck << fmt::format("# ---- block {}: {} case(s)\n", b, block.cases.size());
  deck << "units si\natom_style sphere\natom_modify map array\nboundary m m m\nnewton off\n"
          "comm_modify vel yes\n";
  deck << fmt::format("region domain block {} {} {} {} {} {} units box\n", g17(lo.x()), g17(hi.x()), g17(lo.y()),
                      g17(hi.y()), g17(lo.z()), g17(hi.z()));
  deck << fmt::format("create_box {} domain\n", block.atoms.size());
  for (const AtomRef& a : block.atoms) {
    const Case& c = group[a.case_index];
    const BodySpec& body = c.bodies[a.body];
    const Vec3 x = position(a);
    // Mass and inertia through diameter and density: rho = m / (4/3 pi r^3) (1 kg at d = 1 m: 6/pi).
    const double density = body.mass / (4.0 / 3.0 * kPi * body.radius * body.radius * body.radius);
    deck << fmt::format("# atom {}: case \"{}\" body \"{}\"\n", a.id, c.label, body.name);
    deck << fmt::format("create_atoms {} single {} {} {} units box\n", a.type, g17(x.x()), g17(x.y()), g17(x.z()));
    deck << fmt::format("set atom {} diameter {} density {}\n", a.id, g17(2.0 * body.radius), g17(density));
  }
  // A skin of a tenth of the smallest radius, rebuilt whenever needed: the default SI skin (1 mm)
  // with delayed rebuilds misses contacts ("Dangerous builds").
  deck << fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes\n", g17(kSkinPerRadius * smallest_radius));
  deck << "pair_style granular\n";
  deck << "# bodies of different cases never touch: null coefficients\n";
  deck << "pair_coeff * * hooke 0.0 0.0 tangential linear_nohistory 0.0 0.0\n";
  for (const AtomRef& a : block.atoms)
    for (const AtomRef& o : block.atoms)
      if (o.id > a.id && o.case_index == a.case_index) {
        const Case& c = group[a.case_index];
        deck << fmt::format("pair_coeff {} {} {}\n", a.type, o.type,
                            detail::contact_coefficients(c, c.bodies[a.body], c.bodies[o.body], false, mapping));
      }
  auto wall_fix = [&](std::size_t w) {
    deck << fmt::format("fix wall_{0} wall_{0} wall/gran granular {1} zplane {2} NULL contacts\n", w + 1,
                        block.walls[w].coefficients, g17(block.walls[w].height));
  };
  for (std::size_t w = 0; w < block.walls.size(); ++w) {
    deck << fmt::format("group wall_{} id{}\n", w + 1, ids(block.walls[w].atoms));
    wall_fix(w);
  }
  for (std::size_t w = 0; w < block.container.size(); ++w) {
    const detail::ContainerWall& wall = block.container[w];
    const std::string at = g17(wall.position);
    deck << fmt::format("fix container_{} all wall/gran granular {} {}plane {} {}\n", w + 1, wall.coefficients,
                        wall.axis, wall.below ? at : "NULL", wall.below ? "NULL" : at);
  }
  // A body with its rotation locked translates only: fix nve keeps its omega, nve/sphere turns the rest.
  std::vector<int> locked;
  for (const AtomRef& a : block.atoms)
    if (group[a.case_index].bodies[a.body].lock_rotation) locked.push_back(a.id);
  if (locked.empty()) {
    deck << "fix integrate all nve/sphere\n";
  } else {
    deck << fmt::format("group locked id{}\ngroup turning subtract all locked\n", ids(locked));
    deck << "fix integrate turning nve/sphere\nfix integrate_locked locked nve\n";
  }
  deck << fmt::format("timestep {}\n", g17(first.dt));
  deck << "thermo 0\n";
  auto gravity_fixes = [&] {
    for (std::size_t g = 0; g < block.gravities.size(); ++g) {
      const Vec3 gv = block.gravities[g].gravity;
      if (gv.norm() == 0.0) continue;
      const Vec3 dir = gv.normalized();
      deck << fmt::format("group gravity_{} id{}\n", g + 1, ids(block.gravities[g].atoms));
      deck << fmt::format("fix gravity_{0} gravity_{0} gravity {1} vector {2} {3} {4}\n", g + 1, g17(gv.norm()),
                          g17(dir.x()), g17(dir.y()), g17(dir.z()));
    }
  };
  auto launch = [&] {
    for (const AtomRef& a : block.atoms) {
      const BodySpec& body = group[a.case_index].bodies[a.body];
      deck << fmt::format("set atom {} vx {} vy {} vz {} omega {} {} {}\n", a.id, g17(body.velocity.x()),
                          g17(body.velocity.y()), g17(body.velocity.z()), g17(body.angular_velocity.x()),
                          g17(body.angular_velocity.y()), g17(body.angular_velocity.z()));
    }
  };
  const long settle_steps = std::lround(first.settle_time / first.dt);
  const long steps = std::lround(first.duration / first.dt);
  const long gravity_steps = first.gravity_start > 0.0 ? std::min(steps, std::lround(first.gravity_start / first.dt)) : 0;
  if (first.gravity_start <= 0.0) gravity_fixes();
  if (settle_steps > 0) {
    deck << "# settle at rest, then launch at t = 0\n";
    deck << fmt::format("run {}\n", settle_steps);
    deck << "reset_timestep 0\n";
    // fix wall/gran converts a Tsuji coefficient to its damping in place in init(), which every `run`
    // calls: the launch run would damp with Tsuji(Tsuji(x)) (docs/references/lammps.md). The
    // standard mapping defines the wall again, at rest, so that it is converted once; the naive
    // mapping keeps what a user's deck of two runs gets.
    if (mapping != Mapping::naive)
      for (std::size_t w = 0; w < block.walls.size(); ++w)
        if (block.walls[w].coefficients.find("damping tsuji") != std::string::npos) {
          deck << fmt::format("unfix wall_{}\n", w + 1);
          wall_fix(w);
        }
  }
  launch();
  // a settling bed: a frame at every check of [stop], so that its settled frame is one of them
  const bool settles = !block.container.empty() && first.stop.enabled;
  const int every = settles ? first.stop.check_every : detail::frame_every(block, group);
  const bool thinned = every != first.record_every;
  if (thinned) stick_fixes(deck, block);
  deck << fmt::format("dump atoms all custom {} atoms_{}.dump {}\n", every, b, atom_columns(block, thinned));
  deck << "dump_modify atoms format float %.17g sort id\n";
  if (block.has_pairs) {
    // Sphere pairs: atom ids and the force on the first atom (compute pair/local, same neighbour loop).
    deck << "compute pair_atoms all property/local patom1 patom2\n";
    deck << "compute pair_force all pair/local dist fx fy fz\n";
    deck << fmt::format("dump pairs all local {} pairs_{}.dump c_pair_atoms[1] c_pair_atoms[2] c_pair_force[1] "
                        "c_pair_force[2] c_pair_force[3] c_pair_force[4]\n",
                        settles ? every : first.record_every, b);
    deck << "dump_modify pairs format float %.17g\n";
  }
  if (settles) {
    // [stop]: no check before min_time (the cloud starts at rest); then fix halt at the first check
    // below the threshold, and the hold window after it, within the duration.
    const long check = first.stop.check_every;
    const long first_check = (std::lround(std::ceil(first.stop.min_time / first.dt)) + check - 1) / check * check;
    const long before = std::min(steps, first_check);
    const long hold = std::lround(first.stop.hold_time / first.dt);
    deck << "compute ke_translation all ke\ncompute ke_rotation all erotate/sphere\n";
    deck << "variable kinetic_energy equal c_ke_translation+c_ke_rotation\n";
    deck << fmt::format("run {}\n", before);
    deck << fmt::format("fix settled all halt {} v_kinetic_energy < {} error continue\n", check,
                        g17(first.stop.kinetic_energy));
    deck << fmt::format("run {}\n", steps - before);
    deck << "unfix settled\n";
    deck << fmt::format("# the hold window: min({0}, {1} - step) (LAMMPS has no min())\n", hold, steps);
    deck << fmt::format("run $(({0}+({1}-step)-abs({0}-({1}-step)))/2)\n", hold, steps);
  } else if (gravity_steps > 0) {
    deck << "# gravity switched on at gravity_start after the launch\n";
    deck << fmt::format("run {}\n", gravity_steps);
    gravity_fixes();
    deck << fmt::format("run {}\n", steps - gravity_steps);
  } else {
    deck << fmt::format("run {}\n", steps);
  }
}

// A case of several plates (deck.cpp maps it as a container: a fix wall/gran per plate on every atom,
// no wall contact dumped): a bed in a container (Case::container), whose observables read positions,
// velocities and spins only, and the sphere pairs (no contact torques, no sphere-plate contacts).
std::string container_unavailable_reason(const Case& c) {
  if (!c.container)
    return "more than one plate is mapped for a bed in a container only (its wall contacts are not dumped)";
  if (c.settle_time > 0.0 || c.gravity_start > 0.0) return "a settling bed with [settle] or a delayed gravity is not mapped";
  for (const BodySpec& b : c.bodies)
    if (b.shape == Shape::plate && b.normal.normalized().cwiseAbs().maxCoeff() != 1.0)
      return "this adapter maps axis-aligned walls only (fix wall/gran xplane, yplane, zplane)";
  for (const auto& [name, m] : c.materials)
    if (m.spinning_friction > 0.0) return "twisting between two spheres is not mapped by this adapter";
  return "";
}

}  // namespace

const char* to_string(Mapping m) { return m == Mapping::workaround ? "workaround" : "naive"; }

std::string unavailable_reason(const Case& c) {
  if (c.model == NormalModel::flores)
    return "LAMMPS 29Sep2021 pair granular has no Flores hysteretic damping (damping: velocity, mass_velocity, "
           "viscoelastic, tsuji)";
  if (c.tangential == TangentialMode::onestep)
    return "one-step tangential history (Chrono's OneStep) has no counterpart in LAMMPS (linear_nohistory is a "
           "dashpot only)";
  for (const auto& [name, m] : c.materials) {
    if (m.cohesion.model == CohesionModel::constant)
      return "LAMMPS has no constant cohesion force (its dmt/jkr cohesion grows with the radius and is tied to the "
             "normal law)";
    if (m.cohesion.model == CohesionModel::perko) return "LAMMPS has no Perko (van der Waals) cohesion";
    if (m.cohesion.model == CohesionModel::dmt)
      return "LAMMPS dmt pull-off is 2 pi gamma R (linear in R), ours C_2 sqrt(R): not mapped";
  }
  int spheres = 0;
  for (const BodySpec& b : c.bodies) {
    if (b.shape == Shape::box) return "LAMMPS granular has no box particle (spheres only)";
    if (b.shape != Shape::sphere) continue;
    ++spheres;
    if (b.motion != Motion::free) return "fixed or prescribed spheres are not mapped by this adapter";
  }
  if (detail::is_container(c)) return container_unavailable_reason(c);
  for (const BodySpec& b : c.bodies)  // one plate at most
    if (b.shape == Shape::plate && b.normal.normalized() != Vec3::UnitZ())
      return "this adapter maps plates facing +z only (fix wall/gran zplane)";
  if (spheres > 1) {
    for (const auto& [name, m] : c.materials)
      if (m.rolling_friction > 0.0 || m.spinning_friction > 0.0)
        return "rolling/twisting torques between two spheres are not extracted by this adapter";
  }
  return "";
}

std::vector<GivenParameter> given_parameters(const Case& c, Mapping mapping) {
  std::vector<GivenParameter> given;
  for (const ContactType& type : contact_types(c)) {
    const BodySpec& j = c.bodies[type.j];
    const std::vector<GivenParameter> pair =
        detail::given_parameters(c, c.bodies[type.i], j, j.shape == Shape::plate, mapping, type.name);
    given.insert(given.end(), pair.begin(), pair.end());
  }
  return given;
}

std::vector<std::size_t> block_of_cases(const std::vector<Case>& group, Mapping mapping) {
  return detail::block_of_cases(detail::make_layout(group, mapping), group.size());
}

std::vector<std::size_t> detail::block_of_cases(const Layout& layout, std::size_t cases) {
  std::vector<std::size_t> block(cases, 0);
  for (std::size_t b = 0; b < layout.blocks.size(); ++b)
    for (std::size_t k : layout.blocks[b].cases) block[k] = b;
  return block;
}

std::string make_deck(const std::vector<Case>& group, Mapping mapping) {
  std::ostringstream deck;
  if (group.empty()) return "";
  deck << fmt::format("# demcheck: test \"{}\", model {}, mapping {}, {} case(s); generated, do not edit\n",
                      group.front().test, to_string(group.front().model), to_string(mapping), group.size());
  const detail::Layout layout = detail::make_layout(group, mapping);
  for (std::size_t b = 0; b < layout.blocks.size(); ++b) write_block(deck, group, layout, b, mapping);
  return deck.str();
}

}  // namespace demcheck::lammps
