// How a group of cases is laid out in one deck: blocks of cases (one LAMMPS simulation each, separated
// by `clear`, at most kMaxGroupsPerBlock LAMMPS groups), the atoms of each block, and which wall fix
// and gravity fix each atom belongs to. Cases of a block sit case_spacing() apart along y.
#pragma once

#include <string>
#include <vector>

#include "demcheck/lammps/lammps.h"

namespace demcheck::lammps::detail {

// LAMMPS allows 32 groups, "all" included; keep a margin for the integration group.
constexpr int kMaxGroupsPerBlock = 28;

struct WallFix {
  std::string coefficients;  // after `wall/gran granular`
  double height = 0.0;       // zplane lo
  std::vector<int> atoms;
  std::vector<double> frictions;  // mu of each atom's contact with the wall (mixed), in atom order
};
// A wall of a container (a case with more than one plate: a settling bed), acting on every atom of
// its block: `fix wall/gran granular <coefficients> <axis>plane <position> NULL` when the bed lies on
// the + side of it (`below`), `NULL <position>` when on the - side. Its contacts are not dumped.
struct ContainerWall {
  char axis = 'z';
  bool below = true;
  double position = 0.0;
  std::string coefficients;
};
struct GravityFix {
  Vec3 gravity = Vec3::Zero();
  std::vector<int> atoms;
};
struct Block {
  std::vector<std::size_t> cases;  // indices into the group
  std::vector<AtomRef> atoms;      // id order; AtomRef::case_index indexes the group
  std::vector<WallFix> walls;
  std::vector<ContainerWall> container;  // a container case is alone in its block
  std::vector<GravityFix> gravities;
  std::vector<int> wall_of_atom;   // index into walls per atom (id - 1), -1 = none
  bool has_pairs = false;          // a case with two spheres: dump the pair forces
};

struct Layout {
  std::vector<Block> blocks;
  double spacing = 0.0;
};

Layout make_layout(const std::vector<Case>& group, Mapping mapping);

// A case of more than one plate: a container, its walls axis-aligned (unavailable_reason).
bool is_container(const Case& c);

// The offset of case position `slot` within its block.
Vec3 case_offset(double spacing, std::size_t slot);

// Steps between the dumped frames of a block: the cases' record_every, or kMinFrameEvery when the
// scenario asks for finer frames and the block allows thinning (sphere-wall contacts only, one mu per
// wall, no settle or delayed gravity, a whole number of thinned frames). Thinned frames carry, per
// wall, the fraction of the steps since the previous frame at which the atom stuck (not at the
// Coulomb limit while touching), from `fix ave/atom`: the sliding flag still covers every step.
constexpr int kMinFrameEvery = 10;
int frame_every(const Block& block, const std::vector<Case>& group);

// The Coulomb limit counts as reached within this relative margin: |F_t| >= mu |F_n| (1 - margin).
// One value for the flag read from the dumps (trajectory.cpp) and the stick flag in the deck.
constexpr double kSlidingRelativeMargin = 1e-6;

// The layout-taking forms of block_of_cases and to_trajectory (lammps.h), for a caller that has
// the group's layout already: it is computed once per group, not once per case.
std::vector<std::size_t> block_of_cases(const Layout& layout, std::size_t cases);
Trajectory to_trajectory(const std::vector<Case>& group, std::size_t case_index, const Layout& layout,
                         const std::vector<DumpFrame>& block_frames);

}  // namespace demcheck::lammps::detail
