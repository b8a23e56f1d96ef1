// [report] of a scenario file: whose trajectories the report keeps and compares (docs/scenarios.md).
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "harness/scenario/scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

constexpr std::array<std::string_view, 2> kReportKeys{"keep_trajectories", "compare_trajectories"};
// A choice's error lists the cases when there are this few, else names the first and the last.
constexpr std::size_t kLabelsListed = 8;

std::string expect_case_labels(const std::vector<std::string_view>& labels) {
  if (labels.size() <= kLabelsListed) return "a case label of this scenario (one of " + join(labels) + ")";
  return fmt::format("a case label of this scenario (one of its {} labels, {} to {})", labels.size(), labels.front(),
                     labels.back());
}

// "all", "none" or an array of the scenario's case labels, each at most once.
CaseChoice read_case_choice(const Section& report, std::string_view name, const std::vector<std::string_view>& labels) {
  const toml::node& node = *report.find(name);
  const std::string key = report.key(name);
  const std::string expected = "\"all\", \"none\" or a non-empty array of case labels";
  if (const auto* word = node.as_string()) {
    if (word->get() == "all") return {.all = true};
    if (word->get() == "none") return {};
    report.reader().fail_at(node, key, fmt::format("expected {}, got {}", expected, describe(node)));
  }
  const toml::array& array = report.reader().array(node, key, expected);
  CaseChoice choice;
  for (std::size_t k = 0; k < array.size(); ++k) {
    const std::string element = fmt::format("{}[{}]", key, k);
    const std::string label = report.reader().string(array[k], element);
    if (std::find(labels.begin(), labels.end(), label) == labels.end())
      report.reader().fail_at(array[k], element, fmt::format("expected {}, got {}{}", expect_case_labels(labels),
                                                             describe(array[k]), did_you_mean(label, labels)));
    if (std::find(choice.labels.begin(), choice.labels.end(), label) != choice.labels.end())
      report.reader().fail_at(array[k], element, fmt::format("expected each case at most once, got \"{}\" again", label));
    choice.labels.push_back(label);
  }
  return choice;
}

}  // namespace

ReportChoice read_report(const Section& root, const std::vector<std::string>& case_labels) {
  ReportChoice out;
  const auto report = root.section_if("report");
  if (!report) return out;  // the kind's defaults
  report->allow_only(kReportKeys);
  const std::vector<std::string_view> labels(case_labels.begin(), case_labels.end());
  if (report->has("keep_trajectories")) out.keep_trajectories = read_case_choice(*report, "keep_trajectories", labels);
  if (report->has("compare_trajectories"))
    out.compare_trajectories = read_case_choice(*report, "compare_trajectories", labels);
  return out;
}

}  // namespace demcheck::scenario_detail
