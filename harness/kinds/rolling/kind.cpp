// The row of rolling in the registry, and its picture.
#include "moving_body_picture.h"
#include "rolling.h"

namespace demcheck::kinds::rolling {

nlohmann::json pictures(const std::string& test) {
  return moving_body_picture(test,
                             {{"series", "contact_norm"}, {"columns", {"mr_x", "mr_y", "mr_z"}}, {"label", "|rolling torque| (N m)"}},
                             "the norm of the contact's rolling torque (mr)");
}

// The dimension of each metric (the scale of the invariance rows' floor).
Dimension dimension(std::string_view metric) {
  return look_up({{"slip_end_time", Dimension::time}, {"slip_end_speed", Dimension::speed},
                   {"pure_rolling_time", Dimension::time}, {"stop_time", Dimension::time},
                   {"stop_distance", Dimension::length}, {"rolling_torque_mean", Dimension::torque},
                   {"rolling_torque_spread", Dimension::ratio}},
                 metric);
}

// One case per model: its trajectory is drawn and compared between codes.
Kind kind() {
  return {.name = "rolling",
          .observe = observe,
          .predict = predict,
          .compare_trajectories = {.all = true},
          .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::rolling
