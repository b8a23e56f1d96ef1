// Observables through the registry of kinds: each kind's folder says what it measures
// (harness/kinds/<kind>/observe.cpp).
#include "harness/observe/observables.h"

#include "harness/kinds/kinds.h"

namespace demcheck {

Observables extract_observables(const Case& c, const Trajectory& t) {
  Observables o;
  if (t.frames.size() < 2) return o;
  const kinds::Kind* kind = kinds::find(c.kind.name);
  if (kind != nullptr && kind->observe != nullptr) kind->observe(c, t, o);
  return o;
}

Observables extract_sweep_observables(const std::vector<const Case*>& cases,
                                      const std::vector<const Observables*>& per_case) {
  if (cases.empty()) return {};
  const kinds::Kind* kind = kinds::find(cases.front()->kind.name);
  if (kind == nullptr || kind->observe_sweep == nullptr) return {};
  return kind->observe_sweep(cases, per_case);
}

}  // namespace demcheck
