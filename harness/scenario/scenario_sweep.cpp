// [sweep]: one numeric key of the file takes a list of values, one case per value.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "harness/scenario/scenario_parts.h"

namespace demcheck::scenario_detail {

namespace {

// Two sweep values closer than this are one value (ranges that overlap, linspace and values).
constexpr double kDuplicateTolerance = 1e-9;
// A range includes `to` when it lies within step * this of the last step.
constexpr double kRangeEndTolerance = 1e-9;
// Guard against a step typo (1e-9 for 1e-1) producing millions of simulations.
constexpr std::int64_t kMaxSweepValues = 100000;
constexpr IntBound kDigits{0, 12};
constexpr IntBound kLinspaceCount{2, kMaxSweepValues};

constexpr std::array<std::string_view, 8> kSweepKeys{"name",     "target", "digits",         "values",
                                                     "linspace", "ranges", "nightly_ranges", "nightly_digits"};
constexpr std::array<std::string_view, 3> kLinspaceKeys{"from", "to", "count"};
constexpr std::array<std::string_view, 3> kRangeKeys{"from", "to", "step"};
// Tables whose numbers describe one case; tolerances and the sweep itself are the same for all cases.
constexpr std::array<std::string_view, 5> kSweepableTables{"run", "gravity", "materials", "bodies",
                                                           "observe"};

bool is_bare_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

// "bodies.ball.position[2]" -> bodies, ball, position, [2]. Empty when the text is not such a path.
std::vector<PathStep> split_target(std::string_view text) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (true) {
    const std::size_t start = i;
    while (i < text.size() && is_bare_key_char(text[i])) ++i;
    if (i == start) return {};
    steps.push_back({std::string(text.substr(start, i - start)), std::nullopt});
    while (i < text.size() && text[i] == '[') {
      const std::size_t digits_start = ++i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
      if (i == digits_start || i >= text.size() || text[i] != ']') return {};
      steps.push_back({"", std::stoul(std::string(text.substr(digits_start, i - digits_start)))});
      ++i;
    }
    if (i == text.size()) return steps;
    if (text[i] != '.') return {};
    ++i;
  }
}

// Follows the path through the tree; fails at sweep.target when it leaves the file.
const toml::node& resolve_target(const Section& sweep, const toml::table& root,
                                 const std::vector<PathStep>& path) {
  const auto fail = [&](const std::string& why) {
    sweep.fail("target", "expected a path to a numeric key in this file; " + why);
  };
  const toml::node* node = &root;
  std::string walked;
  for (const PathStep& step : path) {
    const std::string where = walked.empty() ? "the file" : walked;
    if (step.index) {
      const auto* array = node->as_array();
      if (array == nullptr) fail(fmt::format("{} is not an array", where));
      if (*step.index >= array->size()) {
        fail(fmt::format("{} has {} elements, no [{}]", where, array->size(), *step.index));
      }
      node = &(*array)[*step.index];
      walked += fmt::format("[{}]", *step.index);
    } else {
      const auto* table = node->as_table();
      if (table == nullptr) fail(fmt::format("{} is {}, not a table", where, describe(*node)));
      node = table->get(step.key);
      if (node == nullptr) {
        std::vector<std::string> keys;
        for (auto&& [key, value] : *table) keys.emplace_back(key.str());
        const std::vector<std::string_view> views(keys.begin(), keys.end());
        fail(fmt::format("{} has no key \"{}\"{}", where, step.key, did_you_mean(step.key, views)));
      }
      walked += (walked.empty() ? "" : ".") + step.key;
    }
  }
  if (!node->is_integer() && !node->is_floating_point()) {
    fail(fmt::format("{} is {}, not a number", walked, describe(*node)));
  }
  return *node;
}

void add_values(const Section& sweep, const toml::node& node, std::vector<SweepPoint>& points) {
  const Reader& reader = sweep.reader();
  const toml::array& array = reader.array(node, sweep.key("values"), "a non-empty array of numbers");
  for (std::size_t k = 0; k < array.size(); ++k) {
    const double v = reader.number(array[k], fmt::format("{}[{}]", sweep.key("values"), k), kAnyNumber);
    points.push_back({v, line_of(array[k])});
  }
}

// `count` values from `from` to `to`, both endpoints exact.
void add_linspace(const Section& linspace, std::vector<SweepPoint>& points) {
  linspace.allow_only(kLinspaceKeys);
  const double from = linspace.number("from", kAnyNumber);
  const double to = linspace.number("to", kAnyNumber);
  if (!(to > from)) {
    linspace.fail("to", fmt::format("expected a number > from ({}), got {}", format_number(from),
                                    format_number(to)));
  }
  const int count = linspace.integer("count", kLinspaceCount);
  for (int k = 0; k < count; ++k) {
    const double v = k == count - 1 ? to : from + (to - from) * k / (count - 1);
    points.push_back({v, linspace.line()});
  }
}

// from, from + step, ... up to `to`; value k is from + k * step (no accumulated round-off).
void add_range(const Section& range, std::vector<SweepPoint>& points) {
  range.allow_only(kRangeKeys);
  const double from = range.number("from", kAnyNumber);
  const double to = range.number("to", kAnyNumber);
  if (to < from) {
    range.fail("to", fmt::format("expected a number >= from ({}), got {}", format_number(from),
                                 format_number(to)));
  }
  const double step = range.number("step", kPositive);
  const double steps = std::floor((to - from) / step + kRangeEndTolerance);
  if (steps + 1 > static_cast<double>(kMaxSweepValues)) {
    range.fail("step", fmt::format("expected a step giving at most {} values, got {} ({} values)",
                                   kMaxSweepValues, format_number(step), format_number(steps + 1)));
  }
  for (std::int64_t k = 0; k <= static_cast<std::int64_t>(steps); ++k) {
    points.push_back({from + static_cast<double>(k) * step, range.line()});
  }
}

void add_ranges(const Section& sweep, const char* name, const toml::node& node, std::vector<SweepPoint>& points) {
  const Reader& reader = sweep.reader();
  const toml::array& array =
      reader.array(node, sweep.key(name), "a non-empty array of { from, to, step } tables");
  for (std::size_t k = 0; k < array.size(); ++k) {
    const std::string key = fmt::format("{}[{}]", sweep.key(name), k);
    add_range(Section(reader, reader.table(array[k], key), key), points);
  }
}

// Sorted ascending; of values within kDuplicateTolerance, the first (smallest) is kept.
std::vector<SweepPoint> sorted_unique(std::vector<SweepPoint> points) {
  std::stable_sort(points.begin(), points.end(),
                   [](const SweepPoint& a, const SweepPoint& b) { return a.value < b.value; });
  std::vector<SweepPoint> out;
  for (const SweepPoint& p : points) {
    if (out.empty() || p.value - out.back().value > kDuplicateTolerance) out.push_back(p);
  }
  return out;
}

}  // namespace

std::optional<Sweep> read_sweep(const Section& root, bool nightly) {
  const auto s = root.section_if("sweep");
  if (!s) return std::nullopt;
  s->allow_only(kSweepKeys);
  Sweep sweep;
  sweep.name = s->string("name");
  sweep.target = s->string("target");
  sweep.path = split_target(sweep.target);
  if (sweep.path.empty()) {
    s->fail("target", fmt::format("expected a dotted path such as materials.bead.restitution or "
                                  "bodies.ball.position[2], got \"{}\"",
                                  sweep.target));
  }
  if (std::find(kSweepableTables.begin(), kSweepableTables.end(), sweep.path.front().key) ==
      kSweepableTables.end()) {
    s->fail("target", fmt::format("expected a path under one of {} (the keys of one case), got \"{}\"",
                                  join(kSweepableTables), sweep.target));
  }
  sweep.target_is_integer = resolve_target(*s, root.table(), sweep.path).is_integer();
  sweep.digits = s->integer_or("digits", kDigits, sweep.digits);
  const int nightly_digits = s->integer_or("nightly_digits", kDigits, sweep.digits);
  if (nightly) sweep.digits = nightly_digits;

  std::vector<SweepPoint> points;
  if (const toml::node* values = s->find("values")) add_values(*s, *values, points);
  if (s->has("linspace")) add_linspace(s->section("linspace"), points);
  if (const toml::node* ranges = s->find("ranges")) add_ranges(*s, "ranges", *ranges, points);
  // Finer sweeps (near a threshold) that only the nightly run adds; always validated.
  std::vector<SweepPoint> nightly_points;
  if (const toml::node* ranges = s->find("nightly_ranges")) add_ranges(*s, "nightly_ranges", *ranges, nightly_points);
  if (nightly) points.insert(points.end(), nightly_points.begin(), nightly_points.end());
  if (points.empty()) {
    root.reader().fail(s->line(), "sweep", "expected at least one of values, linspace, ranges");
  }
  sweep.points = sorted_unique(std::move(points));
  if (static_cast<std::int64_t>(sweep.points.size()) > kMaxSweepValues) {
    root.reader().fail(s->line(), "sweep",
                       fmt::format("expected at most {} values, got {}", kMaxSweepValues,
                                   sweep.points.size()));
  }
  // Labels are the cases' names in results.json: two values must not share one.
  for (std::size_t k = 1; k < sweep.points.size(); ++k) {
    const std::string label = sweep_label(sweep, sweep.points[k].value);
    if (label == sweep_label(sweep, sweep.points[k - 1].value)) {
      s->fail("digits", fmt::format("expected enough digits to tell the sweep values apart; {} and {} "
                                    "both give the label \"{}\"",
                                    format_number(sweep.points[k - 1].value),
                                    format_number(sweep.points[k].value), label));
    }
  }
  return sweep;
}

void write_sweep_value(toml::table& root, const Sweep& sweep, double value) {
  toml::node* parent = &root;
  for (std::size_t k = 0; k + 1 < sweep.path.size(); ++k) {
    const PathStep& step = sweep.path[k];
    parent = step.index ? &(*parent->as_array())[*step.index] : parent->as_table()->get(step.key);
  }
  // An integer key (record_every) stays an integer when the value is one, so that it still validates.
  const bool as_integer = sweep.target_is_integer && value == std::trunc(value) &&
                          std::abs(value) < 9.0e15;  // exactly representable as both
  const PathStep& last = sweep.path.back();
  auto replace = [&](auto new_value) {
    if (last.index) {
      toml::array& array = *parent->as_array();
      array.replace(array.cbegin() + static_cast<std::ptrdiff_t>(*last.index), new_value);
    } else {
      parent->as_table()->insert_or_assign(last.key, new_value);
    }
  };
  if (as_integer) {
    replace(static_cast<std::int64_t>(value));
  } else {
    replace(value);
  }
}

std::string sweep_label(const Sweep& sweep, double value) {
  std::string number = fmt::format("{:.{}f}", value, sweep.digits);
  // A value that rounds to zero from below would print "-0.00".
  if (number.front() == '-' && number.find_first_not_of("-0.") == std::string::npos) number.erase(0, 1);
  return sweep.name + "=" + number;
}

}  // namespace demcheck::scenario_detail
