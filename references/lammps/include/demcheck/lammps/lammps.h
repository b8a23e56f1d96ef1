// LAMMPS (pair_style granular, fix wall/gran granular) as a reference code: one input deck per group
// of cases, run by Debian's `lmp` ("29 Sep 2021 - Update 2"), dumps read back into Trajectories.
// The mapping from our models onto LAMMPS's is in mapping.h (and docs/references/lammps.md).
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/given.h"
#include "demcheck/core/reference.h"
#include "demcheck/core/trajectory.h"

namespace demcheck::lammps {

// workaround: explicit wall stiffnesses (E*, 8 G*), the Tsuji coefficient that honours e, twisting
// sds with the static contact radius. naive: what a user trusting LAMMPS's defaults writes
// (hertz/material on the wall, plain `tsuji` with e, `mindlin NULL`, `twisting marshall`).
enum class Mapping { workaround, naive };

const char* to_string(Mapping m);

// The case features the adapter expresses (an allow-list; capabilities.h).
Capabilities capabilities();

// The reference code; name "lammps" for both mappings. The binary is $DEMCHECK_LMP, else "lmp".
ReferenceCode reference_code(Mapping mapping);
// The registry's entries: the workaround mapping ("lammps") and the naive one ("lammps (naive)").
std::vector<ReferenceCode> reference_codes();

// The program name used: $DEMCHECK_LMP if set and non-empty, else "lmp".
std::string lmp_program();

// The MPI launcher: $DEMCHECK_MPIRUN if set and non-empty, else "mpirun".
std::string mpirun_program();

// The command line and environment that run `lmp <arguments>` on `ranks` MPI ranks: plain for one
// rank, else `mpirun -np ranks` ($DEMCHECK_MPIRUN, else "mpirun") with one thread per rank.
// OpenMPI refuses root without its two ALLOW variables (other MPIs ignore them) and refuses more
// ranks than cores unless oversubscription is allowed.
struct Launch {
  std::vector<std::string> argv;
  std::vector<std::string> environment;
  std::string what;  // for messages: "lmp" or "mpirun -np 2 lmp"
};
Launch lmp_launch(const std::vector<std::string>& arguments, int ranks);

// Why LAMMPS cannot run this case ("" = it can): Flores, constant/Perko/our DMT cohesion, a box,
// fixed or prescribed spheres, a plate not facing +z, one-step tangential history, rolling or
// twisting resistance between two spheres (not extracted).
std::string unavailable_reason(const Case& c);

// Atom ids of a deck: LAMMPS atom `id` (1-based within its block) is body `body` (index in
// Case::bodies) of case `case_index` (index in the group).
struct AtomRef {
  int id = 0;
  int type = 0;
  std::size_t case_index = 0;
  int body = 0;
};

// The input deck for a group of runnable cases (same dt, duration, settle_time, gravity_start,
// record_every). Cases run in blocks (one simulation each, `clear` between them); block b writes
// atoms_<b>.dump (per atom) and, if a case of it has two spheres, pairs_<b>.dump.
std::string make_deck(const std::vector<Case>& group, Mapping mapping);

// What the deck gives LAMMPS for each contact type of a runnable case (given.h): the numbers of its
// pair_coeff and wall/gran lines, normalised with LAMMPS's own derivations (docs/references/lammps.md).
// A settling bed's walls carry the coefficients of its bead of smallest moment of inertia; for the
// Hertz bed they equal every bead's but for the rolling spring, which is not listed.
std::vector<GivenParameter> given_parameters(const Case& c, Mapping mapping);

// One frame of `dump custom` with the columns the deck asks for.
struct AtomRow {
  int id = 0;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  bool wall_contact = false;                 // f_wall[1] of the atom's wall fix
  Vec3 wall_force = Vec3::Zero();            // force of the wall on the atom, f_wall[2..4]
  bool stuck = false;                        // thinned frames: stuck at a step since the last frame
};
// One row of the `dump local` of sphere pairs: atom ids, centre distance, force on atom_1.
struct PairRow {
  int atom_1 = 0, atom_2 = 0;
  double distance = 0.0;
  Vec3 force_on_1 = Vec3::Zero();
};
struct DumpFrame {
  long step = 0;
  std::vector<AtomRow> atoms;   // sorted by id
  std::vector<PairRow> pairs;
};

// Parses atoms.dump text (throws std::runtime_error with the line number on malformed input).
std::vector<DumpFrame> parse_atom_dump(const std::string& text);
// Adds pairs.dump text to frames of the same steps (throws on a step missing from `frames`).
void parse_pair_dump(const std::string& text, std::vector<DumpFrame>& frames);

// The block of each case of the group (which atoms_<b>.dump holds it).
std::vector<std::size_t> block_of_cases(const std::vector<Case>& group, Mapping mapping);

// The Trajectory of case `case_index` of the group from the parsed dumps of its block.
Trajectory to_trajectory(const std::vector<Case>& group, std::size_t case_index, Mapping mapping,
                         const std::vector<DumpFrame>& block_frames);

}  // namespace demcheck::lammps
