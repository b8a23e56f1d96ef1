// The row of spinning in the registry, and its picture.
#include "moving_body_picture.h"
#include "spinning.h"

namespace demcheck::kinds::spinning {

nlohmann::json pictures(const std::string& test) {
  return moving_body_picture(test,
                             {{"series", "contact_norm"}, {"columns", {"mt_x", "mt_y", "mt_z"}}, {"label", "|spinning torque| (N m)"}},
                             "the norm of the contact's spinning torque (mt)");
}

// One case per model: its trajectory is drawn and compared between codes.
Kind kind() {
  return {.name = "spinning",
          .observe = observe,
          .predict = predict,
          .compare_trajectories = {.all = true},
          .pictures = pictures};
}

}  // namespace demcheck::kinds::spinning
