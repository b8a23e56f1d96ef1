// The row of spinning in the registry, and its picture.
#include "moving_body_picture.h"
#include "spinning.h"

namespace demcheck::kinds::spinning {

nlohmann::json pictures(const std::string& test) {
  return moving_body_picture(test,
                             {{"series", "contact_norm"}, {"columns", {"mt_x", "mt_y", "mt_z"}}, {"label", "|spinning torque| (N m)"}},
                             "the norm of the contact's spinning torque (mt)");
}

// The dimension of each metric (the scale of the invariance rows' floor).
Dimension dimension(std::string_view metric) {
  return look_up({{"spin_stop_time", Dimension::time}, {"spin_torque_mean", Dimension::torque},
                   {"spin_torque_spread", Dimension::ratio}, {"static_overlap", Dimension::length}},
                 metric);
}

// One case per model: its trajectory is drawn and compared between codes.
Kind kind() {
  return {.name = "spinning",
          .observe = observe,
          .predict = predict,
          .compare_trajectories = {.all = true},
          .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::spinning
