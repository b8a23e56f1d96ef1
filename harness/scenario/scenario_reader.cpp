// Validated reads from a toml++ tree; see scenario_reader.h.
#include "harness/scenario/scenario_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numeric>

namespace demcheck::scenario_detail {

namespace {

bool in_bound(double v, Bound b) {
  const bool above = b.lo_open ? v > b.lo : v >= b.lo;
  const bool below = b.hi_open ? v < b.hi : v <= b.hi;
  return above && below;
}

// " > 0", " in [0, 1]", or "" for any number.
std::string bound_text(Bound b) {
  const bool has_lo = b.lo > -kInfinity;
  const bool has_hi = b.hi < kInfinity;
  if (has_lo && has_hi) {
    return fmt::format(" in {}{}, {}{}", b.lo_open ? '(' : '[', format_number(b.lo),
                       format_number(b.hi), b.hi_open ? ')' : ']');
  }
  if (has_lo) return fmt::format(" {} {}", b.lo_open ? ">" : ">=", format_number(b.lo));
  if (has_hi) return fmt::format(" {} {}", b.hi_open ? "<" : "<=", format_number(b.hi));
  return "";
}

// Levenshtein distance, ignoring case.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 0; i < a.size(); ++i) {
    current[0] = i + 1;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i])) ==
                        std::tolower(static_cast<unsigned char>(b[j]));
      current[j + 1] = std::min({previous[j + 1] + 1, current[j] + 1, previous[j] + (same ? 0 : 1)});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// A quoted number ("0.5") is the most common type mistake; say so.
std::string quoted_number_hint(const toml::node& node) {
  const auto* s = node.as_string();
  if (s == nullptr) return "";
  const std::string& text = s->get();
  double parsed = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) return "";
  return " (a string; remove the quotes)";
}

}  // namespace

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

std::string format_vector(const Vec3& v) {
  return fmt::format("[{}, {}, {}]", format_number(v.x()), format_number(v.y()),
                     format_number(v.z()));
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    out += names[i];
  }
  return out;
}

std::string expect_number(Bound b) { return "a number" + bound_text(b); }

std::string expect_integer(IntBound b) {
  if (b.hi == std::numeric_limits<int>::max()) return fmt::format("an integer >= {}", b.lo);
  return fmt::format("an integer in [{}, {}]", b.lo, b.hi);
}

std::string expect_one_of(std::span<const std::string_view> names) {
  return "one of " + join(names);
}

std::string describe(const toml::node& node) {
  if (const auto* s = node.as_string()) return fmt::format("\"{}\"", s->get());
  if (const auto* i = node.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = node.as_floating_point()) {
    std::string out = format_number(f->get());
    // Show 2.0 as "2.0", not "2": it tells an integer-only key why it was refused.
    if (out.find_first_not_of("-0123456789") == std::string::npos) out += ".0";
    return out;
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    return a->size() == 1 ? "an array of 1 element" : fmt::format("an array of {} elements", a->size());
  }
  if (node.is_table()) return "a table";
  return "a date/time";
}

std::string closest(std::string_view word, std::span<const std::string_view> candidates) {
  // Two edits at most, and fewer for short words, so that the suggestion is a likely typo.
  const std::size_t max_edits = std::clamp<std::size_t>(word.size() / 3, 1, 2);
  std::string best;
  std::size_t best_distance = max_edits + 1;
  for (std::string_view candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates) {
  const std::string guess = closest(word, candidates);
  return guess.empty() ? "" : "; did you mean " + guess + "?";
}

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

std::vector<Entry> in_file_order(const toml::table& table) {
  struct Keyed {
    Entry entry;
    int column;
  };
  std::vector<Keyed> keyed;
  for (auto&& [key, node] : table) {
    keyed.push_back({{std::string(key.str()), static_cast<int>(key.source().begin.line), &node},
                     static_cast<int>(key.source().begin.column)});
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return std::pair(a.entry.line, a.column) < std::pair(b.entry.line, b.column);
  });
  std::vector<Entry> out;
  for (Keyed& k : keyed) out.push_back(std::move(k.entry));
  return out;
}

// ---- Reader ----

void Reader::set_swept(std::string key, int line, std::string note) {
  swept_key_ = std::move(key);
  swept_line_ = line;
  swept_note_ = std::move(note);
}

void Reader::fail(int line, std::string_view key, std::string_view what) const {
  throw ScenarioError(fmt::format("{}:{}: {}: {}", file_, std::max(line, 1), key, what));
}

void Reader::fail_at(const toml::node& node, std::string_view key, std::string_view what) const {
  if (!swept_key_.empty() && key == swept_key_) {
    fail(swept_line_, key, std::string(what) + swept_note_);
  }
  fail(line_of(node), key, what);
}

double Reader::number(const toml::node& node, std::string_view key, Bound b) const {
  double v = 0.0;
  if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    v = f->get();
  } else {
    fail_at(node, key,
            fmt::format("expected {}, got {}{}", expect_number(b), describe(node),
                        quoted_number_hint(node)));
  }
  if (!std::isfinite(v)) {
    fail_at(node, key, fmt::format("expected a finite number{}, got {}", bound_text(b), describe(node)));
  }
  if (!in_bound(v, b)) fail_at(node, key, fmt::format("expected {}, got {}", expect_number(b), describe(node)));
  return v;
}

int Reader::integer(const toml::node& node, std::string_view key, IntBound b) const {
  const auto* i = node.as_integer();
  if (i == nullptr) {
    fail_at(node, key, fmt::format("expected {}, got {}", expect_integer(b), describe(node)));
  }
  const std::int64_t v = i->get();
  if (v < b.lo || v > b.hi) {
    // Above the int range the short form ">= 1" would not explain the refusal.
    const std::string expected = v > b.hi ? fmt::format("an integer in [{}, {}]", b.lo, b.hi)
                                          : expect_integer(b);
    fail_at(node, key, fmt::format("expected {}, got {}", expected, v));
  }
  return static_cast<int>(v);
}

std::string Reader::text(const toml::node& node, std::string_view key) const {
  const auto* s = node.as_string();
  if (s == nullptr) fail_at(node, key, "expected a string, got " + describe(node));
  return s->get();
}

std::string Reader::string(const toml::node& node, std::string_view key) const {
  const auto* s = node.as_string();
  if (s == nullptr || s->get().empty()) {
    fail_at(node, key, "expected a non-empty string, got " + describe(node));
  }
  return s->get();
}

bool Reader::boolean(const toml::node& node, std::string_view key) const {
  const auto* b = node.as_boolean();
  if (b == nullptr) fail_at(node, key, "expected true or false, got " + describe(node));
  return b->get();
}

Vec3 Reader::vec3(const toml::node& node, std::string_view key, Bound each) const {
  const auto* a = node.as_array();
  const std::string expected = "an array of 3 numbers" + bound_text(each);
  if (a == nullptr || a->size() != 3) {
    fail_at(node, key, fmt::format("expected {}, got {}", expected, describe(node)));
  }
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = number((*a)[static_cast<std::size_t>(k)], fmt::format("{}[{}]", key, k), each);
  return v;
}

Vec3 Reader::direction(const toml::node& node, std::string_view key) const {
  const Vec3 v = vec3(node, key);
  // stableNorm: neither 1e-200 nor 1e200 components may underflow or overflow to a bogus length.
  const double length = v.stableNorm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    fail_at(node, key, "expected a non-zero array of 3 numbers, got " + format_vector(v));
  }
  return v / length;
}

std::size_t Reader::choice(const toml::node& node, std::string_view key,
                           std::span<const std::string_view> names) const {
  const auto* s = node.as_string();
  if (s != nullptr) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (s->get() == names[k]) return k;
    }
  }
  const std::string hint = s != nullptr ? did_you_mean(s->get(), names) : "";
  fail_at(node, key, fmt::format("expected {}, got {}{}", expect_one_of(names), describe(node), hint));
}

const toml::table& Reader::table(const toml::node& node, std::string_view key) const {
  const auto* t = node.as_table();
  if (t == nullptr) fail_at(node, key, "expected a table, got " + describe(node));
  return *t;
}

const toml::array& Reader::array(const toml::node& node, std::string_view key,
                                 std::string_view expected) const {
  const auto* a = node.as_array();
  if (a == nullptr || a->empty()) {
    const std::string got = a == nullptr ? describe(node) : "an empty array";
    fail_at(node, key, fmt::format("expected {}, got {}", expected, got));
  }
  return *a;
}

// ---- Section ----

int Section::line() const { return std::max(line_of(*table_), 1); }

std::string Section::key(std::string_view name) const {
  return path_.empty() ? std::string(name) : path_ + "." + std::string(name);
}

void Section::allow_only(std::span<const std::string_view> allowed) const {
  for (const Entry& e : in_file_order(*table_)) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    reader_->fail(e.line, key(e.key),
                  fmt::format("unknown key; expected one of {}{}", join(allowed),
                              did_you_mean(e.key, allowed)));
  }
}

void Section::fail(std::string_view name, std::string_view what) const {
  const toml::node* node = find(name);
  if (node == nullptr) reader_->fail(line(), key(name), what);
  reader_->fail_at(*node, key(name), what);
}

void Section::fail_missing(std::string_view name, std::string_view expected) const {
  reader_->fail(line(), key(name), fmt::format("missing required key; expected {}", expected));
}

const toml::node& Section::required(std::string_view name, std::string_view expected) const {
  const toml::node* node = find(name);
  if (node == nullptr) fail_missing(name, expected);
  return *node;
}

double Section::number(std::string_view name, Bound b) const {
  return reader_->number(required(name, expect_number(b)), key(name), b);
}

double Section::number_or(std::string_view name, Bound b, double fallback) const {
  return has(name) ? number(name, b) : fallback;
}

int Section::integer(std::string_view name, IntBound b) const {
  return reader_->integer(required(name, expect_integer(b)), key(name), b);
}

int Section::integer_or(std::string_view name, IntBound b, int fallback) const {
  return has(name) ? integer(name, b) : fallback;
}

std::string Section::string(std::string_view name) const {
  return reader_->string(required(name, "a non-empty string"), key(name));
}

std::string Section::string_or(std::string_view name, std::string fallback) const {
  return has(name) ? string(name) : fallback;
}

std::string Section::text_or(std::string_view name, std::string fallback) const {
  return has(name) ? reader_->text(*find(name), key(name)) : fallback;
}

bool Section::boolean_or(std::string_view name, bool fallback) const {
  return has(name) ? reader_->boolean(*find(name), key(name)) : fallback;
}

Vec3 Section::vec3(std::string_view name, Bound each) const {
  return reader_->vec3(required(name, "an array of 3 numbers" + bound_text(each)), key(name), each);
}

Vec3 Section::vec3_or(std::string_view name, const Vec3& fallback) const {
  return has(name) ? vec3(name) : fallback;
}

Vec3 Section::direction(std::string_view name) const {
  return reader_->direction(required(name, "a non-zero array of 3 numbers"), key(name));
}

Vec3 Section::direction_or(std::string_view name, const Vec3& fallback) const {
  return has(name) ? direction(name) : fallback;
}

Section Section::section(std::string_view name) const {
  const toml::node* node = find(name);
  if (node == nullptr) {
    reader_->fail(line(), key(name), path_.empty() ? "missing required table" : "missing required key; expected a table");
  }
  return Section(*reader_, reader_->table(*node, key(name)), key(name));
}

std::optional<Section> Section::section_if(std::string_view name) const {
  if (!has(name)) return std::nullopt;
  return section(name);
}

std::vector<std::pair<std::string, Section>> Section::subsections() const {
  std::vector<std::pair<std::string, Section>> out;
  for (const Entry& e : in_file_order(*table_)) {
    out.emplace_back(e.key, Section(*reader_, reader_->table(*e.node, key(e.key)), key(e.key)));
  }
  return out;
}

}  // namespace demcheck::scenario_detail
