// The row of sliding in the registry, and its picture.
#include "moving_body_picture.h"
#include "sliding.h"

namespace demcheck::kinds::sliding {

nlohmann::json pictures(const std::string& test) {
  return moving_body_picture(test,
                             {{"series", "body_norm"}, {"columns", {"tx", "ty", "tz"}}, {"label", "|torque on the body| (N m)"}},
                             "the norm of the torque on the body");
}

// The dimension of each metric (the scale of the invariance rows' floor).
Dimension dimension(std::string_view metric) {
  return look_up({{"distance", Dimension::length}, {"stop_time", Dimension::time}},
                 metric);
}

// One case per model: its trajectory is drawn and compared between codes.
Kind kind() {
  return {.name = "sliding",
          .observe = observe,
          .predict = predict,
          .compare_trajectories = {.all = true},
          .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::sliding
