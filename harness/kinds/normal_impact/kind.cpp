// The row of normal_impact in the registry, and its picture.
#include "normal_impact.h"

namespace demcheck::kinds::normal_impact {

// e' against e for every code and model over the sweep, from the rows alone (no trajectory).
nlohmann::json pictures(const std::string& test) {
  nlohmann::json figure = {
      {"layout", "value_against_expected"},
      {"file", test + "_restitution"},
      {"title", "Normal impact: e' against e"},
      {"metric", "e_out"},
      {"reference", "analytic"},
      {"label_key", "e"},
      {"identity", {0, 1}},
      {"axes_title", "Normal impact: restitution out against restitution in"},
      {"x_label", "e (input)"},
      {"y_label", "e' (measured)"},
      {"residual_label", "|e' - e|"},
      {"caption", "e' (metric e_out) against the input e for every code and model; the black line is e' = e. "
                  "Lower panel: |e' - e| (the rows' abs_err against the closed form)"}};
  return nlohmann::json::array({figure});
}

// The dimension of each metric (the scale of the invariance rows' floor).
Dimension dimension(std::string_view metric) {
  return look_up({{"e_out", Dimension::ratio}, {"max_overlap", Dimension::length}, {"contact_time", Dimension::time},
                   {"peak_normal_force", Dimension::force}},
                 metric);
}

// A sweep of about a hundred impacts: no trajectory is kept unless the scenario's [report] names the
// cases (harness/scenarios/3_normal_impact.toml keeps and compares one).
Kind kind() {
  return {.name = "normal_impact", .observe = observe, .predict = predict, .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::normal_impact
