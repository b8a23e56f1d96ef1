// The row of cohesion in the registry, and its picture.
#include "cohesion.h"

namespace demcheck::kinds::cohesion {

// Per model: the contact's normal force and overlap against time, one line per case and code.
nlohmann::json pictures(const std::string& test) {
  nlohmann::json figure = {
      {"layout", "contact_series"},
      {"file", test + "_force_overlap"},
      {"title", "Cohesion: normal force and overlap"},
      {"suptitle", "Cohesion: normal force and overlap against time"},
      // f_n is the whole normal force, cohesion included (docs/report-data.md): f_c is not added again.
      {"panels",
       {{{"dot", {{"fn_x", "fn_y", "fn_z"}, {"nx", "ny", "nz"}}}, {"label", "{model}\nnormal force f_n . n (N)"}},
        {{"column", "overlap"}, {"label", "overlap (m)"}}}},
      {"legend_title", "case (colour), code (line)"},
      {"caption", "Per model: the normal force (f_n, cohesion included, projected on the contact normal) and the "
                  "overlap of the contact against time, one line per case (colour) and code (line style); gaps: no "
                  "contact."}};
  return nlohmann::json::array({figure});
}

// The dimension of each metric (the scale of the invariance rows' floor).
Dimension dimension(std::string_view metric) {
  return look_up({{"held", Dimension::ratio}, {"min_overlap", Dimension::length}, {"settled_net_force", Dimension::force},
                   {"settled_elastic_force", Dimension::force}, {"bond_number", Dimension::ratio}},
                 metric);
}

// A few cases: every trajectory is kept for the picture.
Kind kind() {
  return {.name = "cohesion",
          .observe = observe,
          .predict = predict,
          .keep_trajectories = {.all = true},
          .pictures = pictures,
          .dimension = dimension};
}

}  // namespace demcheck::kinds::cohesion
