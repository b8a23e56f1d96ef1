// Names of the test kinds: the words used in scenario files ([test].kind) and in results.json.
#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "demcheck/core/case.h"

namespace demcheck {

namespace {

// One table, so that to_string and parse_test_kind cannot disagree.
constexpr std::array<std::pair<TestKind, const char*>, 8> kTestKindNames{{
    {TestKind::stack, "stack"},
    {TestKind::cohesion, "cohesion"},
    {TestKind::normal_impact, "normal_impact"},
    {TestKind::oblique_impact, "oblique_impact"},
    {TestKind::sliding, "sliding"},
    {TestKind::rolling, "rolling"},
    {TestKind::spinning, "spinning"},
    {TestKind::settling, "settling"},
}};

}  // namespace

const char* to_string(TestKind k) {
  for (const auto& [kind, name] : kTestKindNames) {
    if (kind == k) return name;
  }
  return "?";
}

std::optional<TestKind> parse_test_kind(std::string_view name) {
  for (const auto& [kind, kind_name] : kTestKindNames) {
    if (name == kind_name) return kind;
  }
  return std::nullopt;
}

}  // namespace demcheck
