// Observables extracted from a trajectory, the same way for every code (ARCHITECTURE: a difference
// in a table is a difference in physics, not in post-processing). Nothing here simulates.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcheck/core/case.h"
#include "demcheck/core/trajectory.h"

namespace demcheck {

struct Observables {
  std::map<std::string, double> values;       // metric -> value (NaN: could not be measured)
  std::map<std::string, std::string> notes;   // metric -> how it was measured, or why it is NaN
};

// Per-case metrics, by Case::kind:
//  normal_impact  e_out, contact_time, max_overlap
//  oblique_impact phi_deg, e_t, e_n, omega_out, slid_throughout (1/0)
//  sliding        distance, stop_time
//  rolling        slip_end_time, slip_end_speed, pure_rolling_time, stop_time, stop_distance,
//                 rolling_torque_mean, rolling_torque_spread
//  spinning       spin_stop_time, spin_torque_mean, spin_torque_spread, static_overlap
//  stack          lateral_drift_max, spin_max, max_speed_end, overlap_<lower>_<upper>
//  cohesion       held (1/0), settled_elastic_force, settled_net_force, min_overlap
//  settling       settle_time, kinetic_energy_end, container_load_ratio, bed_height, packing_fraction,
//                 coordination_number, escaped
Observables extract_observables(const Case& c, const Trajectory& t);

// Metrics over one model's sweep (the cases of one model, in any order, with their observables):
//  oblique_impact onset_full_sliding_deg, omega_saturation_deg
Observables extract_sweep_observables(const std::vector<const Case*>& cases,
                                      const std::vector<const Observables*>& per_case);

}  // namespace demcheck
