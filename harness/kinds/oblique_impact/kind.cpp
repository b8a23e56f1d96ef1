// The row of oblique_impact in the registry, and its pictures.
#include "oblique_impact.h"

namespace demcheck::kinds::oblique_impact {

// Per model: e_t and omega' against the measured impact angle, from the rows alone, with the closed
// form, each code's onset of full sliding and the rigid-body threshold.
nlohmann::json pictures(const std::string& test) {
  nlohmann::json figure = {
      {"layout", "metrics_against_metric"},
      {"file", test + "_{model}"},
      {"title", "Oblique impact, {model}"},
      {"suptitle", "Oblique impact ({model}): tangential restitution and spin against the impact angle"},
      {"x", {{"metric", "phi_deg"}, {"label_key", "phi"}, {"label", "impact angle phi (deg)"}}},
      {"panels", {{{"metric", "e_t"}, {"label", "e_t"}}, {{"metric", "omega_out"}, {"label", "omega' (rad/s)"}}}},
      {"closed_form", {{"reference", "analytic"}, {"legend", "closed form (analytic)"}}},
      {"code_lines", {{"metric", "onset_full_sliding_deg"}, {"legend", "onset of full sliding (per code)"}}},
      {"reference_line",
       {{"metric", "onset_full_sliding_deg"},
        {"reference", "analytic"},
        {"legend", "rigid threshold {value} deg"},
        {"caption", "; dashed: the rigid-body threshold {value} deg."}}},
      {"caption", "{model}: e_t and omega' against the impact angle for every code; thin black: the closed form "
                  "(rows' expected, reference analytic, where it applies); dotted verticals: each code's "
                  "onset_full_sliding_deg"}};
  return nlohmann::json::array({figure});
}

// The dimension of each metric (the scale of the invariance rows' floor).
Dimension dimension(std::string_view metric) {
  return look_up({{"phi_deg", Dimension::angle_deg}, {"e_t", Dimension::ratio}, {"e_n", Dimension::ratio},
                   {"omega_out", Dimension::spin}, {"omega_out_signed", Dimension::spin}, {"v_t_out", Dimension::speed},
                   {"slid_throughout", Dimension::ratio},
                   {"onset_full_sliding_deg", Dimension::angle_deg}, {"omega_saturation_deg", Dimension::angle_deg}},
                 metric);
}

// A sweep of about 150 angles per model: no trajectory is kept unless the scenario's [report] asks.
Kind kind() {
  return {.name = "oblique_impact",
          .observe = observe,
          .observe_sweep = observe_sweep,
          .predict = predict,
          .predict_sweep = predict_sweep,
          .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::oblique_impact
