#include "recorded_tests.h"

namespace demcheck::chrono {

namespace {

// Tests 5 and 7 name their extras by their content (the shape, the plate's thickness), not by file.
const std::vector<RecordedTest>& recorded_tests() {
  static const std::vector<RecordedTest> tests = {
      {.id = "t1", .kind = "stack", .label = "5 spheres"},
      {.id = "t2",
       .kind = "cohesion",
       .columns = {"adhesion_N", "pull_N", "final_overlap_m", "result"},
       .settings = cohesion_settings,
       .metrics = cohesion_metrics,
       .label = "g={:.1f}"},
      {.id = "t3",
       .kind = "normal_impact",
       .columns = {"e_out", "t_contact_s", "max_overlap_m", "contacts_at_end"},
       .settings = normal_impact_settings,
       .metrics = normal_impact_metrics,
       .label = "e={:.3f}"},
      {.id = "t4",
       .kind = "oblique_impact",
       .columns = {"phi_deg", "e_t", "omega_out", "e_n"},
       .settings = oblique_impact_settings,
       .metrics = oblique_impact_metrics,
       .label = "phi={:.1f}",
       .tangential_memory = true},
      {.id = "t5",
       .kind = "sliding",
       .columns = {"shape", "t_stop_s", "dist_at_stop_m", "dist_final_m", "final_vx"},
       .settings = sliding_settings,
       .metrics = sliding_metrics,
       .label = "box v0=5",
       .file_qualifier = false,
       .tangential_memory = true},
      {.id = "t6",
       .kind = "rolling",
       .columns = {"mu_r", "t_slip_end_s", "v_slip_end", "t_stop_s", "dist_stop_m", "vx_at_2s"},
       .settings = rolling_settings,
       .metrics = rolling_metrics,
       .label = "v0=1",
       .tangential_memory = true},
      {.id = "t7",
       .kind = "spinning",
       .columns = {"plateT", "overlap_m", "rc_flat_m", "rc_chrono_m", "torque_meas_Nm", "torque_flat_Nm", "t_stop_s"},
       .settings = spinning_settings,
       .metrics = spinning_metrics,
       .label = "w0=1",
       .file_qualifier = false},
  };
  return tests;
}

}  // namespace

const RecordedTest* recorded_test(std::string_view id) {
  for (const RecordedTest& t : recorded_tests())
    if (t.id == id) return &t;
  return nullptr;
}

}  // namespace demcheck::chrono
