// Closed-form expectations for a Case, keyed by the metric names the observables report.
//
// Conventions for finding bodies in a Case:
// - the plate is the first body with shape plate;
// - the moving body is the first body with motion free;
// - the other body of the pair is the first sphere other than the moving body, else the plate;
// - a plate has infinite radius and mass; a fixed or prescribed body has infinite mass (physics.md sec. 1);
// - the pair's restitution, friction, rolling and spinning friction are the minimum of the two
//   materials' values, and its cohesion force the minimum of the two materials' laws evaluated at
//   the pair's R (physics.md sec. 1, "Chrono's rule"); E* comes from both materials (physics.md eq. (9));
// - g = |Case::gravity|, taken to act along the plate normal (the two-body tests are level).
//
// Metrics by Case::kind (absent when the closed form does not apply):
// - normal_impact: e_out; hertz with e == 1 also contact_time, max_overlap (v = |v_i - v_j| along
//   the line of centres, or along the plate normal).
// - oblique_impact: omega_out, e_t, both only for phi >= phi_th (the closed forms hold in the
//   full-sliding regime only). Sweep-level: threshold_angle_deg.
// - sliding: distance, stop_time (|v| of the moving body).
// - rolling: slip_end_time, slip_end_speed, stop_time, stop_distance, rolling_torque_mean; only
//   for a sphere launched without spin (the closed form starts from w = 0).
// - spinning: spin_stop_time, spin_torque_mean, static_overlap (flat plate, R = r, M = m, load m g,
//   w0 = |w . n|).
// - stack: overlap_<lower>_<upper> for each touching pair of the column on the plate (ordered by
//   height along the plate normal), load = weight of all spheres above the contact;
//   lateral_drift_max = 0, spin_max = 0.
// - cohesion: held (1, 0, or NaN at the knife edge), settled_elastic_force and settled_net_force
//   when held.
// Rolling, spinning and stack assume no cohesion: with a cohesive pair they are absent. Sliding holds
// with cohesion too: the Coulomb limit acts on the net normal force, which carries m g.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcheck/core/case.h"

namespace demcheck::analytic {

struct Expectation {
  double value;      // NaN: reported, not asserted (see note)
  std::string note;  // the equation cited, or why not asserted
};

// Closed-form expected values for one case, keyed by metric name. Metrics without a closed form
// are absent. Throws std::invalid_argument if a body the kind needs is missing.
std::map<std::string, Expectation> predict(const Case& c);

// Sweep-level expectations over all cases of one model of one scenario (oblique_impact:
// threshold_angle_deg, present only if all cases share one mu and e).
std::map<std::string, Expectation> predict_sweep(const std::vector<Case>& cases_of_one_model);

}  // namespace demcheck::analytic
