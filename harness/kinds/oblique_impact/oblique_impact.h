// Test 4, oblique impact (docs/physics.md sec. 7.4): a non-rotating sphere hits a plate at an angle
// phi from its normal, swept; tangential restitution and spin against phi, and the onset of full
// sliding over the sweep.
#pragma once

#include "harness/kinds/kinds.h"

namespace demcheck::kinds::oblique_impact {

// phi_deg, e_t, e_n, omega_out, omega_out_signed, v_t_out, slid_throughout (1/0)
void observe(const Case& c, const Trajectory& t, Observables& o);
// onset_full_sliding_deg, omega_saturation_deg
Observables observe_sweep(const std::vector<const Case*>& cases, const std::vector<const Observables*>& per_case);
// omega_out, e_t and their signed forms, only for phi >= phi_th (the closed forms hold in the full-sliding regime only)
Expectations predict(const Case& c);
// The rigid-body threshold angle beside both sweep metrics, when all cases share one mu and e.
Expectations predict_sweep(const std::vector<Case>& cases_of_one_model);
nlohmann::json pictures(const std::string& test);

}  // namespace demcheck::kinds::oblique_impact
