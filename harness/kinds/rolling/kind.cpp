// The row of rolling in the registry, and its picture.
#include "moving_body_picture.h"
#include "rolling.h"

namespace demcheck::kinds::rolling {

nlohmann::json pictures(const std::string& test) {
  return moving_body_picture(test,
                             {{"series", "contact_norm"}, {"columns", {"mr_x", "mr_y", "mr_z"}}, {"label", "|rolling torque| (N m)"}},
                             "the norm of the contact's rolling torque (mr)");
}

// One case per model: its trajectory is drawn and compared between codes.
Kind kind() {
  return {.name = "rolling",
          .observe = observe,
          .predict = predict,
          .compare_trajectories = {.all = true},
          .pictures = pictures};
}

}  // namespace demcheck::kinds::rolling
