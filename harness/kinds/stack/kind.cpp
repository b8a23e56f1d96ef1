// The row of stack in the registry, and its picture.
#include "stack.h"

namespace demcheck::kinds::stack {

// The final height of every sphere per code and model, and the column's lateral drift against time.
nlohmann::json pictures(const std::string& test) {
  nlohmann::json figure = {
      {"layout", "final_and_spread"},
      {"file", test + "_positions_drift"},
      {"title", "Stack: final positions and lateral drift"},
      {"suptitle", "Stack: final positions and lateral drift"},
      {"final", {{"column", "z"}, {"label", "final z (m)"}, {"title", "final positions (last kept frame)"}}},
      {"spread",
       {{"columns", {"x", "y"}}, {"label", "max over spheres of sqrt(x^2 + y^2) (m)"}, {"title", "lateral drift"}}},
      {"caption", "Left: z of each sphere at the last kept frame, per code (colour) and model (marker), side by "
                  "side. Right: the largest lateral distance sqrt(x^2 + y^2) of any sphere from the column's "
                  "axis against time."}};
  return nlohmann::json::array({figure});
}

// The dimension of each metric (the scale of the invariance rows' floor); overlap_<lower>_<upper> per pair.
Dimension dimension(std::string_view metric) {
  if (metric.starts_with("overlap_")) return Dimension::length;
  return look_up({{"lateral_drift_max", Dimension::length}, {"spin_max", Dimension::spin},
                  {"max_speed_end", Dimension::speed}},
                 metric);
}

// A few cases: every trajectory is kept for the picture; the drift is compared through the rows.
Kind kind() {
  return {.name = "stack",
          .observe = observe,
          .predict = predict,
          .keep_trajectories = {.all = true},
          .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::stack
