// Lookups in the registry of kinds, and the stages' questions that a kind answers.
#include "harness/kinds/kinds.h"

namespace demcheck::kinds {

std::vector<std::string_view> names() {
  std::vector<std::string_view> out;
  for (const Kind& k : registered()) out.push_back(k.name);
  return out;
}

const Kind* find(std::string_view name) {
  for (const Kind& k : registered())
    if (k.name == name) return &k;
  return nullptr;
}

Expectations predict(const Case& c) {
  const Kind* k = find(c.kind.name);
  return k != nullptr && k->predict != nullptr ? k->predict(c) : Expectations{};
}

Expectations predict_sweep(const std::vector<Case>& cases_of_one_model) {
  if (cases_of_one_model.empty()) return {};
  const Kind* k = find(cases_of_one_model.front().kind.name);
  return k != nullptr && k->predict_sweep != nullptr ? k->predict_sweep(cases_of_one_model) : Expectations{};
}

Dimension dimension_of(const Case& c, std::string_view metric) {
  const Kind* k = find(c.kind.name);
  return k != nullptr && k->dimension != nullptr ? k->dimension(metric) : Dimension::unknown;
}

namespace {

// The scenario's choice where it makes one, else the kind's default (none for an unregistered kind).
const CaseChoice& choice_of(const std::optional<CaseChoice>& scenario, const Case& c, CaseChoice Kind::*field) {
  static const CaseChoice none;
  if (scenario) return *scenario;
  const Kind* k = find(c.kind.name);
  return k != nullptr ? k->*field : none;
}

}  // namespace

bool compares_trajectory(const Scenario& s, const Case& c) {
  return chooses(choice_of(s.report.compare_trajectories, c, &Kind::compare_trajectories), c.label);
}

bool keeps_trajectory(const Scenario& s, const Case& c) {
  return compares_trajectory(s, c) || chooses(choice_of(s.report.keep_trajectories, c, &Kind::keep_trajectories), c.label);
}

}  // namespace demcheck::kinds
