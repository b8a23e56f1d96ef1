#include "demcheck/core/capabilities.h"

#include <algorithm>

namespace demcheck {

std::vector<std::string> case_features(const Case& c) {
  std::vector<std::string> f;
  f.push_back(std::string("kind:") + to_string(c.kind));
  f.push_back(std::string("normal:") + to_string(c.model));
  f.push_back(std::string("tangential:") + to_string(c.tangential));
  f.push_back(std::string("coulomb_reset:") + to_string(c.coulomb_reset));
  if (c.no_tension) f.push_back("no_tension");
  if (c.model == NormalModel::flores) f.push_back(std::string("flores_impact_speed:") + to_string(c.flores_impact_speed));
  int plates = 0;
  for (const BodySpec& b : c.bodies) {
    f.push_back(std::string("shape:") + to_string(b.shape));
    f.push_back(std::string("motion:") + to_string(b.motion));
    if (b.lock_rotation) f.push_back("lock_rotation");
    if (b.shape == Shape::plate) ++plates;
  }
  if (plates > 1) f.push_back("plates:many");
  for (const auto& [name, m] : c.materials) {
    if (m.cohesion.model != CohesionModel::none) {
      f.push_back(std::string("cohesion:") + to_string(m.cohesion.model));
      f.push_back(std::string("coulomb_load:") + to_string(c.coulomb_load));
    }
    if (m.rolling_friction > 0.0) f.push_back("rolling_friction");
    if (m.spinning_friction > 0.0) f.push_back("spinning_friction");
  }
  if (c.settle_time > 0.0) f.push_back("settle");
  if (c.gravity_start > 0.0) f.push_back("gravity_start");
  if (c.stop.enabled) f.push_back("stop_when_settled");
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

std::string undeclared_features(const std::string& code, const Capabilities& capabilities, const Case& c) {
  std::string missing;
  std::string why;
  for (const std::string& feature : case_features(c)) {
    if (std::find(capabilities.features.begin(), capabilities.features.end(), feature) != capabilities.features.end())
      continue;
    missing += (missing.empty() ? "" : ", ") + feature;
    if (const auto it = capabilities.reasons.find(feature); it != capabilities.reasons.end())
      why += (why.empty() ? "" : "; ") + it->second;
  }
  if (missing.empty()) return "";
  return code + " does not declare " + missing + (why.empty() ? " (not mapped by its adapter)" : ": " + why);
}

}  // namespace demcheck
