// [literature.METRIC] of a scenario file: published values every code is graded against
// (docs/scenarios.md).
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "harness/scenario/scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

constexpr std::array<std::string_view, 8> kLiteratureKeys{"metric", "value", "uncertainty", "relative_uncertainty",
                                                          "source", "why",   "cases",       "models"};
// A case list's error lists the cases when there are this few, else names the first and the last.
constexpr std::size_t kLabelsListed = 8;

std::string expect_labels(const std::vector<std::string_view>& labels) {
  if (labels.size() <= kLabelsListed) return "a case label of this scenario (one of " + join(labels) + ")";
  return fmt::format("a case label of this scenario (one of its {} labels, {} to {})", labels.size(), labels.front(),
                     labels.back());
}

// An optional non-empty array of names, each one of `allowed` and each at most once.
std::vector<std::string> read_names(const Section& t, std::string_view name, const std::vector<std::string_view>& allowed,
                                    const std::string& expected_element, std::string_view what) {
  std::vector<std::string> out;
  const toml::node* list = t.find(name);
  if (list == nullptr) return out;
  const toml::array& array = t.reader().array(*list, t.key(name), fmt::format("a non-empty array of {}", what));
  for (std::size_t k = 0; k < array.size(); ++k) {
    const std::string key = fmt::format("{}[{}]", t.key(name), k);
    const std::string item = t.reader().string(array[k], key);
    if (std::find(allowed.begin(), allowed.end(), item) == allowed.end())
      t.reader().fail_at(array[k], key,
                         fmt::format("expected {}, got {}{}", expected_element, describe(array[k]),
                                     did_you_mean(item, allowed)));
    if (std::find(out.begin(), out.end(), item) != out.end())
      t.reader().fail_at(array[k], key, fmt::format("expected each at most once, got \"{}\" again", item));
    out.push_back(item);
  }
  return out;
}

}  // namespace

std::vector<LiteratureValue> read_literature(const Section& root, const std::vector<NormalModel>& models,
                                             const std::vector<std::string>& case_labels, bool has_sweep) {
  std::vector<LiteratureValue> out;
  const auto literature = root.section_if("literature");
  if (!literature) return out;
  std::vector<std::string_view> labels(case_labels.begin(), case_labels.end());
  if (has_sweep) labels.push_back("sweep");  // the sweep-level metrics' case
  std::vector<std::string_view> run_models;
  for (NormalModel m : models) run_models.push_back(name_of(kNormalModelNames, m));
  for (const auto& [name, t] : literature->subsections()) {
    t.allow_only(kLiteratureKeys);
    LiteratureValue v;
    v.metric = t.has("metric") ? t.string("metric") : name;
    v.value = t.number("value", kAnyNumber);
    const bool absolute = t.has("uncertainty"), relative = t.has("relative_uncertainty");
    if (absolute && relative) {
      t.fail("relative_uncertainty",
             fmt::format("expected either uncertainty (line {}) or relative_uncertainty, not both",
                         line_of(*t.find("uncertainty"))));
    }
    if (!absolute && !relative)
      t.fail_missing("uncertainty", "a number > 0 (absolute; or relative_uncertainty, relative to |value|)");
    v.relative = relative;
    v.uncertainty = relative ? t.number("relative_uncertainty", kPositive) : t.number("uncertainty", kPositive);
    v.source = t.string("source");
    v.why = t.has("why") ? t.string("why") : std::string();
    v.cases = read_names(t, "cases", labels, expect_labels(labels), "case labels");
    v.models = read_names(t, "models", run_models,
                          "one of the models in run.models (" + join(run_models) + ")", "models from run.models");
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace demcheck::scenario_detail
