// YADE (Debian's `yade` 2023.02a) as a reference code: one Python script per group of cases, run
// headless in one process (`yade -j1 -n -x script.py`), its binary output read back into Trajectories.
// What maps to which YADE law, and the traps met on the way, are in docs/references/yade.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "demcheck/core/case.h"
#include "demcheck/core/given.h"
#include "demcheck/core/reference.h"
#include "demcheck/core/trajectory.h"

namespace demcheck::yade {

// The YADE counterpart of one case: the law, per-body materials and per-pair values, or the reason
// why YADE has none ("unavailable").
struct CaseMapping {
  bool available = false;
  std::string reason;                 // when unavailable
  std::string law;                    // "mindlin" | "viscel" | "cohfrict"
  nlohmann::json spec;                // the case as the script's driver reads it
  std::vector<std::string> warnings;  // known, documented divergences of the chosen law
};

CaseMapping map_case(const Case& c);

// What the script gives YADE for each contact type of `c` (given.h; empty when YADE cannot run it):
// the numbers map_case writes, normalised with YADE's own derivations (src/given.cpp).
std::vector<GivenParameter> given_parameters(const Case& c);

// The script for a group: the mapped cases (unavailable ones are left out), batched into as few
// scenes as possible (cases far apart in one scene), then the fixed driver. Writes trajectories.bin.
std::string make_script(const std::vector<Case>& group);

// Reads the driver's output (little-endian float64 records, see driver.cpp) into one Trajectory per
// case of the group. `error` is empty on success; `present[k]` says whether case k had any frame.
struct ParsedOutput {
  std::vector<Trajectory> trajectories;
  std::vector<bool> present;
  std::string error;
};
ParsedOutput parse_output(const std::string& bytes, const std::vector<Case>& group);

// YADE's frames are written by a Python call costing ~50-100 us per case, so the driver writes a
// frame at most every kMinFrameEvery steps; with a finer record_every (test 4 asks for every step)
// a per-step runner keeps the sliding flag exact: a thinned frame's flag says the Coulomb limit
// held at every step since the previous frame, which is what record_every = 1 observes.
constexpr int kMinFrameEvery = 10;
int frame_every(const Case& c);

// Frames a case must have: every frame_every steps from 0 to the last step, plus the last step.
std::size_t expected_frames(const Case& c);

// The case features the adapter expresses (an allow-list; capabilities.h).
Capabilities capabilities();

ReferenceCode reference_code();

// The program name used: $DEMCHECK_YADE if set and non-empty, else "yade".
std::string yade_program();

}  // namespace demcheck::yade
