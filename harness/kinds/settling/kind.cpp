// The row of settling in the registry, and its picture.
#include "settling.h"

namespace demcheck::kinds::settling {

// The beads' largest and mean speed against time with the settle time marked, and a side view of the
// bed at the last kept frame.
nlohmann::json pictures(const std::string& test) {
  nlohmann::json figure = {
      {"layout", "speeds_and_side_view"},
      {"file", test + "_speed_bed"},
      {"title", "Settling: speeds and the settled bed"},
      {"suptitle", "Settling: a poured bed comes to rest"},
      {"time_metric", "settle_time"},
      {"speeds",
       {{"x_label", "t (s)"},
        {"label", "bead speed (m/s)"},
        {"title", "largest (thick) and mean (thin) bead speed; dotted: settle time"}}},
      {"side_view",
       {{"columns", {"x", "z"}},
        {"x_label", "x (m)"},
        {"label", "z (m)"},
        {"title", "bead centres at the last kept frame (side view)"}}},
      {"caption", "Left: the beads' largest and mean speed against time, log scale; the dotted line is the settle "
                  "time (kinetic energy below [stop].kinetic_energy), after which the run holds for [stop].hold_time. "
                  "Right: the bead centres at the last kept frame, seen along y."}};
  return nlohmann::json::array({figure});
}

// One bed per model, in a container: the solver runs it on its many-body path, and its trajectory is
// kept for the picture.
Kind kind() {
  return {.name = "settling",
          .observe = observe,
          .predict = predict,
          .keep_trajectories = {.all = true},
          .container = true,
          .needs_stop = true,
          .pictures = pictures};
}

}  // namespace demcheck::kinds::settling
