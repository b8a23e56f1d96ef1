#include "layout.h"

#include <algorithm>
#include <cmath>

#include "demcheck/parameterisation/parameterisation.h"
#include "mapping.h"

namespace demcheck::lammps::detail {

namespace {

// Cases of a block are this far apart beyond the largest distance a body travels, but never more than
// this many diameters of the largest sphere: metres between millimetre beads would ask LAMMPS for more
// atom-sorting bins than it allows.
constexpr double kCaseClearance = 10.0;  // [m]
constexpr double kCaseClearanceDiameters = 20.0;

double largest_sphere_radius(const std::vector<Case>& group) {
  double largest = 0.0;
  for (const Case& c : group)
    for (const BodySpec& b : c.bodies)
      if (b.shape == Shape::sphere) largest = std::max(largest, b.radius);
  return largest;
}

int plate_of(const Case& c) {
  for (std::size_t k = 0; k < c.bodies.size(); ++k)
    if (c.bodies[k].shape == Shape::plate) return static_cast<int>(k);
  return -1;
}

// Largest extent of a case along y over its run: positions plus the distance at its top speed.
double reach(const Case& c) {
  double r = 0.0;
  for (const BodySpec& b : c.bodies) {
    if (b.shape == Shape::plate) continue;
    r = std::max(r, std::abs(b.position.y()) + b.radius + b.velocity.norm() * c.duration);
  }
  return r;
}

}  // namespace

bool is_container(const Case& c) {
  return std::count_if(c.bodies.begin(), c.bodies.end(), [](const BodySpec& b) { return b.shape == Shape::plate; }) > 1;
}

namespace {

// The walls of a container case. The coefficients are those of the bead with the smallest moment of
// inertia against the wall: they are the same for every bead (E*, e, mu of the two materials) but
// for the rolling spring, which is there for stability only (mapping.cpp: its Coulomb limit
// mu_r |F_n| r_i / R_eff = mu_r against a wall is what acts); the smallest bead's spring is the
// softest, so no bead's spring is stiffer than it was designed for.
// The block's next atom: body `body` of case `case_index`, a type of its own (pair coefficients per
// body pair).
int add_atom(Block& block, std::size_t case_index, std::size_t body) {
  AtomRef atom;
  atom.id = static_cast<int>(block.atoms.size()) + 1;
  atom.type = atom.id;
  atom.case_index = case_index;
  atom.body = static_cast<int>(body);
  block.atoms.push_back(atom);
  return atom.id;
}

std::vector<ContainerWall> container_walls(const Case& c, Mapping mapping) {
  const BodySpec* smallest = nullptr;
  for (const BodySpec& b : c.bodies)
    if (b.shape == Shape::sphere &&
        (smallest == nullptr || b.mass * b.radius * b.radius < smallest->mass * smallest->radius * smallest->radius))
      smallest = &b;
  std::vector<ContainerWall> walls;
  if (smallest == nullptr) return walls;
  for (const BodySpec& p : c.bodies) {
    if (p.shape != Shape::plate) continue;
    const Vec3 n = p.normal.normalized();
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    walls.push_back({static_cast<char>('x' + axis), n[axis] > 0.0, p.position[axis],
                     contact_coefficients(c, *smallest, p, true, mapping)});
  }
  return walls;
}

}  // namespace

Vec3 case_offset(double spacing, std::size_t slot) { return Vec3(0.0, spacing * static_cast<double>(slot), 0.0); }

Layout make_layout(const std::vector<Case>& group, Mapping mapping) {
  Layout layout;
  for (const Case& c : group) layout.spacing = std::max(layout.spacing, 2.0 * reach(c));
  const double largest = largest_sphere_radius(group);
  layout.spacing += largest > 0.0 ? std::min(kCaseClearance, kCaseClearanceDiameters * 2.0 * largest) : kCaseClearance;
  Block block;
  auto flush = [&] {
    if (!block.cases.empty()) layout.blocks.push_back(std::move(block));
    block = Block{};
  };
  for (std::size_t k = 0; k < group.size(); ++k) {
    const Case& c = group[k];
    if (is_container(c)) {  // alone in a block: its walls act on all of the block's atoms
      flush();
      block.cases.push_back(k);
      block.gravities.push_back({c.gravity, {}});
      block.container = container_walls(c, mapping);
      for (std::size_t b = 0; b < c.bodies.size(); ++b) {
        if (c.bodies[b].shape != Shape::sphere) continue;
        block.gravities.front().atoms.push_back(add_atom(block, k, b));
        block.wall_of_atom.push_back(-1);
      }
      block.has_pairs = block.atoms.size() > 1;
      flush();
      continue;
    }
    const int plate = plate_of(c);
    // The wall and gravity fixes this case needs; a new block once the groups would run out.
    std::vector<std::string> wall_texts;
    for (const BodySpec& b : c.bodies)
      if (b.shape == Shape::sphere && plate >= 0)
        wall_texts.push_back(contact_coefficients(c, b, c.bodies[plate], true, mapping));
    auto count_groups = [&](const Block& bl) {
      std::size_t walls = bl.walls.size(), gravities = bl.gravities.size();
      for (const std::string& t : wall_texts)
        if (std::none_of(bl.walls.begin(), bl.walls.end(), [&](const WallFix& w) {
              return w.coefficients == t && w.height == c.bodies[plate].position.z();
            }))
          ++walls;
      if (std::none_of(bl.gravities.begin(), bl.gravities.end(), [&](const GravityFix& g) { return g.gravity == c.gravity; }))
        ++gravities;
      return walls + gravities;
    };
    if (!block.cases.empty() && count_groups(block) > static_cast<std::size_t>(kMaxGroupsPerBlock)) flush();
    const std::size_t slot = block.cases.size();
    block.cases.push_back(k);
    std::size_t gravity_index = 0;
    while (gravity_index < block.gravities.size() && block.gravities[gravity_index].gravity != c.gravity) ++gravity_index;
    if (gravity_index == block.gravities.size()) block.gravities.push_back({c.gravity, {}});
    int spheres = 0;
    std::size_t wall_text = 0;
    for (std::size_t b = 0; b < c.bodies.size(); ++b) {
      if (c.bodies[b].shape != Shape::sphere) continue;
      ++spheres;
      const int id = add_atom(block, k, b);
      block.gravities[gravity_index].atoms.push_back(id);
      int wall = -1;
      if (plate >= 0) {
        const std::string& text = wall_texts[wall_text++];
        const double height = c.bodies[plate].position.z();
        for (std::size_t w = 0; w < block.walls.size(); ++w)
          if (block.walls[w].coefficients == text && block.walls[w].height == height) wall = static_cast<int>(w);
        if (wall < 0) {
          block.walls.push_back({text, height, {}, {}});
          wall = static_cast<int>(block.walls.size()) - 1;
        }
        block.walls[static_cast<std::size_t>(wall)].atoms.push_back(id);
        block.walls[static_cast<std::size_t>(wall)].frictions.push_back(
            parameterisation::mixed_coefficients(c.materials.at(c.bodies[b].material), c.materials.at(c.bodies[plate].material)).friction);
      }
      block.wall_of_atom.push_back(wall);
    }
    if (spheres > 1) block.has_pairs = true;
    (void)slot;
  }
  flush();
  return layout;
}

int frame_every(const Block& block, const std::vector<Case>& group) {
  const Case& first = group[block.cases.front()];
  const long steps = std::lround(first.duration / first.dt);
  const bool finer = first.record_every < kMinFrameEvery;
  const bool simple = !block.has_pairs && first.settle_time <= 0.0 && first.gravity_start <= 0.0;
  const bool whole = steps % kMinFrameEvery == 0;
  const bool one_mu = std::all_of(block.walls.begin(), block.walls.end(), [](const WallFix& w) {
    return std::all_of(w.frictions.begin(), w.frictions.end(), [&](double mu) { return mu == w.frictions.front(); });
  });
  return finer && simple && whole && one_mu && !block.walls.empty() ? kMinFrameEvery : first.record_every;
}

}  // namespace demcheck::lammps::detail
