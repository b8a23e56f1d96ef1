// The picture of a test about one body moving on a plate (sliding, rolling, spinning): per model,
// its distance and velocity along the launch direction, |omega| and a torque against time, every code
// overlaid. Only the torque differs between those kinds.
#pragma once

#include <cctype>
#include <string>

#include <nlohmann/json.hpp>

namespace demcheck::kinds {

// `torque` is the fourth panel (reports/plot.py's "body_norm" or "contact_norm" series);
// `torque_text` names it in the caption.
inline nlohmann::json moving_body_picture(const std::string& test, nlohmann::json torque, const std::string& torque_text) {
  std::string title = test;
  if (!title.empty()) title[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(title[0])));
  torque["name"] = "torque";
  nlohmann::json figure = {
      {"layout", "moving_body"},
      {"file", test + "_{model}"},
      {"title", title + ", {model}"},
      {"suptitle", title + " ({model}): the moving body, every code"},
      {"launch", {{"along", "along the launch direction"}, {"norms", "as norms (no launch velocity)"}}},
      {"panels",
       {{{"series", "launch_distance"}, {"label", "distance along launch direction (m)"}, {"norm_label", "|x - x0| (m)"}},
        {{"series", "launch_velocity"}, {"label", "velocity along launch direction (m/s)"}, {"norm_label", "|v| (m/s)"}},
        {{"series", "body_norm"}, {"columns", {"wx", "wy", "wz"}}, {"label", "|omega| (rad/s)"}},
        torque}},
      {"legend_panel", 1},
      {"caption", test + ", {model}: position and velocity {along}, |omega| and " + torque_text +
                      " against time, from the kept (thinned) trajectories."}};
  return nlohmann::json::array({figure});
}

}  // namespace demcheck::kinds
