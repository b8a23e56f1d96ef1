// What a closed form takes from a Case: the bodies it is about and the mixed values of their pair.
// The test kinds (harness/kinds/<kind>/predict.cpp) choose the closed forms; these are their inputs.
//
// Conventions for finding bodies in a Case:
// - the plate is the first body with shape plate;
// - the moving body is the first body with motion free;
// - the other body of the pair is the first sphere other than the moving body, else the plate;
// - a plate has infinite radius and mass; a fixed or prescribed body has infinite mass
//   (docs/physics.md sec. 1.3);
// - the pair's restitution, friction, rolling and spinning friction are the minimum of the two
//   materials' values (sec. 1.4), and its cohesion force the minimum of the two materials' laws
//   evaluated at the pair's R (sec. 4.3); E* comes from both materials (sec. 1.3, eq. 9);
// - g = |Case::gravity|, taken to act along the plate normal (the two-body tests are level).
#pragma once

#include <string>

#include "demcheck/analytic/closed_forms.h"
#include "demcheck/core/case.h"

namespace demcheck::analytic {

// Each throws std::invalid_argument naming the case when the body is missing.
const BodySpec& moving_body(const Case& c);
const BodySpec& partner_of(const Case& c, const BodySpec& moving);  // the first other sphere, else the plate
const BodySpec& plate_of(const Case& c);

// The values of a pair of bodies (docs/physics.md sec. 1.3, 1.4, 4.3).
struct Pair {
  double effective_young, effective_radius, effective_mass;
  double restitution, friction, rolling_friction, spinning_friction, cohesion_force;
};
Pair pair_of(const Case& c, const BodySpec& i, const BodySpec& j);

PairStiffness stiffness_of(const Case& c, const Pair& p);
double gravity_of(const Case& c);  // |g|

// Flores' v_o for a contact that begins at `impact_speed` (physics.md eq. (22)): the impact's own
// speed, v_c below the case's rest speed; with Chrono's rule (floored_at_vc) the larger of it and v_c.
double flores_reference_speed(const Case& c, double impact_speed);

// The contact points a body rests on a plate with: a box on a face has its four lower corners, a
// sphere one point (physics.md sec. 7.5).
int resting_contact_points(const BodySpec& body);

}  // namespace demcheck::analytic
