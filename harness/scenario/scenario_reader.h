// Internal to the scenario parser (harness/scenario/): validated reads from a toml++ tree.
// Every failure throws ScenarioError "FILE:LINE: KEY: what was expected", so that each section reader
// is just a list of keys with their types and ranges.
#pragma once

#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "harness/scenario/scenario.h"

namespace demcheck::scenario_detail {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The allowed interval of a number; printed as "> 0", ">= 0", "in [0, 1]", "in (-1, 0.5)".
struct Bound {
  double lo = -kInfinity;
  double hi = kInfinity;
  bool lo_open = false;
  bool hi_open = false;
};
inline constexpr Bound kAnyNumber{};
inline constexpr Bound kPositive{0.0, kInfinity, true, false};
inline constexpr Bound kNonNegative{0.0, kInfinity, false, false};
inline constexpr Bound kUnitInterval{0.0, 1.0, false, false};

// The allowed closed interval of an integer.
struct IntBound {
  std::int64_t lo = 0;
  std::int64_t hi = std::numeric_limits<int>::max();
};

// Keyword<E> and name_of: core/vocabulary.h (one name table per category).

// Expectation texts: "a number > 0", "an integer in [0, 12]", "one of hooke, hertz, flores".
std::string expect_number(Bound b);
std::string expect_integer(IntBound b);
std::string expect_one_of(std::span<const std::string_view> names);
std::string join(std::span<const std::string_view> names);

// How a value looks in a message: -0.5, 2.0, nan, "text", true, an array of 2 elements, a table.
std::string describe(const toml::node& node);
std::string format_number(double v);
std::string format_vector(const Vec3& v);  // [0, 0, -1]

// The candidate within a couple of edits of `word` (case ignored), or "" when none is that close.
std::string closest(std::string_view word, std::span<const std::string_view> candidates);
// "; did you mean radius?" or "".
std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates);

// A table's entries in the order they appear in the file (toml++ keeps tables sorted by key).
struct Entry {
  std::string key;
  int line = 0;
  const toml::node* node = nullptr;
};
std::vector<Entry> in_file_order(const toml::table& table);

int line_of(const toml::node& node);

// Knows the file name and turns failures into ScenarioError.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // The swept key's node was written by the parser and has no line of its own: errors about it name
  // the [sweep] entry that produced the value, with `note` appended.
  void set_swept(std::string key, int line, std::string note);

  [[noreturn]] void fail(int line, std::string_view key, std::string_view what) const;
  // At the line of `node`, or of the sweep entry for the swept key.
  [[noreturn]] void fail_at(const toml::node& node, std::string_view key, std::string_view what) const;

  // Value reads: check type and range, otherwise fail with "expected ..., got ...".
  double number(const toml::node& node, std::string_view key, Bound b) const;
  int integer(const toml::node& node, std::string_view key, IntBound b) const;
  std::string string(const toml::node& node, std::string_view key) const;  // non-empty
  std::string text(const toml::node& node, std::string_view key) const;    // may be empty
  bool boolean(const toml::node& node, std::string_view key) const;
  Vec3 vec3(const toml::node& node, std::string_view key, Bound each = kAnyNumber) const;
  Vec3 direction(const toml::node& node, std::string_view key) const;  // non-zero, normalised
  std::size_t choice(const toml::node& node, std::string_view key,
                     std::span<const std::string_view> names) const;
  const toml::table& table(const toml::node& node, std::string_view key) const;
  // A non-empty array; `expected` describes it, e.g. "a non-empty array of numbers".
  const toml::array& array(const toml::node& node, std::string_view key,
                           std::string_view expected) const;

  template <class E, std::size_t N>
  E keyword(const toml::node& node, std::string_view key, const std::array<Keyword<E>, N>& words) const {
    std::vector<std::string_view> names;
    for (const Keyword<E>& w : words) names.push_back(w.name);
    return words[choice(node, key, names)].value;
  }

 private:
  std::string file_;
  std::string swept_key_;
  int swept_line_ = 0;
  std::string swept_note_;
};

// One table of the file with its dotted path ("bodies.ball"; "" for the root). Reads its keys.
class Section {
 public:
  Section(const Reader& reader, const toml::table& table, std::string path)
      : reader_(&reader), table_(&table), path_(std::move(path)) {}

  const Reader& reader() const { return *reader_; }
  const toml::table& table() const { return *table_; }
  const std::string& path() const { return path_; }
  int line() const;                            // the table's header line (1 for the root)
  std::string key(std::string_view name) const;  // the full dotted key of `name`
  const toml::node* find(std::string_view name) const { return table_->get(name); }
  bool has(std::string_view name) const { return find(name) != nullptr; }

  // Fails at the first key, in file order, that is not in `allowed`.
  void allow_only(std::span<const std::string_view> allowed) const;
  [[noreturn]] void fail(std::string_view name, std::string_view what) const;  // at the key
  [[noreturn]] void fail_missing(std::string_view name, std::string_view expected) const;

  double number(std::string_view name, Bound b) const;
  double number_or(std::string_view name, Bound b, double fallback) const;
  int integer(std::string_view name, IntBound b) const;
  int integer_or(std::string_view name, IntBound b, int fallback) const;
  std::string string(std::string_view name) const;
  std::string text_or(std::string_view name, std::string fallback) const;
  std::string string_or(std::string_view name, std::string fallback) const;
  bool boolean_or(std::string_view name, bool fallback) const;
  Vec3 vec3(std::string_view name, Bound each = kAnyNumber) const;
  Vec3 vec3_or(std::string_view name, const Vec3& fallback) const;
  Vec3 direction(std::string_view name) const;
  Vec3 direction_or(std::string_view name, const Vec3& fallback) const;
  Section section(std::string_view name) const;  // a required sub-table
  std::optional<Section> section_if(std::string_view name) const;
  // Each entry of this table must itself be a table: [materials.bead], [bodies.ball], ...
  // Returned in file order with their keys ("bead", "ball").
  std::vector<std::pair<std::string, Section>> subsections() const;

  template <class E, std::size_t N>
  E keyword(std::string_view name, const std::array<Keyword<E>, N>& words) const {
    const toml::node* node = find(name);
    if (node == nullptr) {
      std::vector<std::string_view> names;
      for (const Keyword<E>& w : words) names.push_back(w.name);
      fail_missing(name, expect_one_of(names));
    }
    return reader_->keyword(*node, key(name), words);
  }
  template <class E, std::size_t N>
  E keyword_or(std::string_view name, const std::array<Keyword<E>, N>& words, E fallback) const {
    return has(name) ? keyword(name, words) : fallback;
  }

 private:
  const toml::node& required(std::string_view name, std::string_view expected) const;

  const Reader* reader_;
  const toml::table* table_;
  std::string path_;
};

}  // namespace demcheck::scenario_detail
