// Bullet (libbullet 3.24, float64 build, linked in process) as a reference code: the rigid-body
// limit. Bullet is an impulse-based rigid solver (sequential impulses on a velocity-level LCP): it
// has no overlap, no contact stiffness and no normal model, so Hooke, Hertz and Flores cases all run
// the same rigid simulation. Each case is its own btDiscreteDynamicsWorld (docs/references/bullet.md).
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/given.h"
#include "demcheck/core/reference.h"
#include "demcheck/core/run_output.h"

namespace demcheck::bullet {

// Bullet's per-pair contact coefficients as this adapter hands them to Bullet (physics.md sec. 1 mixing: the
// minimum of the two materials). Bullet's rolling and spinning "frictions" are lengths: the torque
// limit is coefficient * |F_n|.
struct PairCoefficients {
  double restitution = 0.0;      // e [-]
  double friction = 0.0;         // mu_s [-]
  double rolling_length = 0.0;   // mu_r r [m]
  double spinning_length = 0.0;  // mu_t r_c [m]
};

// A rolling length that enables Bullet's spinning friction without resisting rolling measurably:
// Bullet adds the spinning constraint only when the combined rolling friction is > 0.
constexpr double kSpinEnablingRollingLength = 1e-12;  // [m]

// The coefficients of bodies a and b of the case (indices into Case::bodies).
PairCoefficients pair_coefficients(const Case& c, int a, int b);

// The static overlap of the case's normal model under the weight m |g| of `body` on a plate
// (physics.md eqs. (63)-(64): Hooke d = F/k_n, Hertz and Flores d = (F/k_n)^(2/3)); r_c = sqrt(2 r d - d^2) (physics.md eq. (54)).
// Bullet has no overlap: this is only used to turn mu_t into the length Bullet expects.
double static_overlap_on_plate(const Case& c, int body, int plate);

// What Bullet is given for each contact type of `c` (given.h): the combined restitution and friction,
// and the rolling and spinning lengths normalised by the lever r_i and by r_c of the static overlap.
std::vector<GivenParameter> given_parameters(const Case& c);

// Why Bullet cannot express the case, or "" if it can.
std::string unavailable_reason(const Case& c);

// One case in one btDiscreteDynamicsWorld.
RunOutput run_case(const Case& c);

// The group runner of the seam: every case in turn, in this process; writes a log of the
// coefficients and outcome of each case to context.work_dir/bullet.log.
std::vector<RunOutput> run_group(const std::vector<Case>& group, const ReferenceContext& context);

std::string version();

// The case features the adapter expresses (an allow-list; capabilities.h).
Capabilities capabilities();

ReferenceCode reference_code();

}  // namespace demcheck::bullet
