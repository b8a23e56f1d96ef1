// The diff of two runs' divergence tables: matching rows, classifying each pair. The text and
// Markdown renderings are in history_text.cpp.
#include "harness/history/history.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <tuple>

namespace demcheck {
namespace {

using RowKey = std::tuple<std::string, std::string, std::string, std::string, std::string,
                          std::string, std::string>;

RowKey key_of(const Row& r) {
  return {r.test, r.case_label, r.model, r.code, r.variant, r.metric, r.reference};
}

bool is_failure(const std::string& status) { return status == "fail" || status == "failed"; }

bool is_good(const std::string& status) {
  return status == "pass" || status == "expected_divergence" || status == "info";
}

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Tolerances and changes: 3 significant digits are enough to judge them.
std::string number(double x) { return std::isnan(x) ? "n/a" : fmt::format("{:.3g}", x); }

// "" when B's value is within the tolerance of A's; else why not. Tolerance: B's, else A's.
std::string moved_beyond_tol(const Row& a, const Row& b) {
  const Row& graded = std::isfinite(b.tol) ? b : a;
  if (std::isnan(a.value) != std::isnan(b.value))
    return std::isnan(a.value) ? "value appeared (was n/a)" : "value became n/a";
  const double change = std::abs(b.value - a.value);  // NaN when both are NaN: not moved
  if (graded.tol_kind == "rel") {
    // Relative to what B is compared with; to A's value when that is 0 or missing.
    const bool use_expected = std::isfinite(b.expected) && b.expected != 0.0;
    const double scale = std::abs(use_expected ? b.expected : a.value);
    const double limit = graded.tol * scale;
    if (!(change > limit)) return "";
    return fmt::format("moved by {} > tol {} x |{}| {} = {} (rel)", number(change),
                       number(graded.tol), use_expected ? "expected" : "value A", number(scale),
                       number(limit));
  }
  // "abs", and any other kind: grade() refuses those, so the absolute reading is the safe one.
  if (!(change > graded.tol)) return "";
  return fmt::format("moved by {} > tol {} ({})", number(change), number(graded.tol),
                     graded.tol_kind.empty() ? "abs" : graded.tol_kind);
}

std::string status_change(const Row& a, const Row& b) {
  std::string why = "status " + a.status + " -> " + b.status;
  return b.note.empty() ? why : why + ": " + b.note;
}

// One matched pair into exactly one list or counter, in the order documented in history.h.
void classify(const Row& a, const Row& b, RunDiff& d) {
  if (is_failure(b.status) && !is_failure(a.status))
    d.new_failures.push_back({a, b, status_change(a, b)});
  else if (is_failure(a.status) && is_good(b.status))
    d.fixed.push_back({a, b, status_change(a, b)});
  else if (a.status != "unavailable" && b.status == "unavailable")
    d.lost.push_back({a, b, status_change(a, b)});
  else if (a.status == "unavailable" && b.status != "unavailable")
    d.gained.push_back({a, b, status_change(a, b)});
  else if (std::isfinite(a.tol) || std::isfinite(b.tol)) {
    std::string why = moved_beyond_tol(a, b);
    if (why.empty())
      ++d.unchanged;
    else
      d.moved.push_back({a, b, why});
  } else if (same_value(a.value, b.value)) {
    ++d.unchanged;
  } else {
    ++d.moved_info;
  }
}

}  // namespace

bool RunDiff::regression() const {
  if (!new_failures.empty() || !moved.empty() || !lost.empty()) return true;
  for (const Row& r : vanished)
    if (r.status == "pass") return true;
  return false;
}

RunDiff diff_runs(const std::vector<Row>& a, const std::vector<Row>& b) {
  // Occurrences of each key in A, in order; a B row takes the first one not yet taken.
  std::map<RowKey, std::vector<size_t>> in_a;
  for (size_t i = 0; i < a.size(); ++i) in_a[key_of(a[i])].push_back(i);
  std::map<RowKey, size_t> taken;
  std::vector<bool> matched(a.size(), false);

  RunDiff d;
  for (const Row& row_b : b) {
    const RowKey key = key_of(row_b);
    auto it = in_a.find(key);
    size_t& next = taken[key];
    if (it != in_a.end() && next < it->second.size()) {
      const size_t i = it->second[next++];
      matched[i] = true;
      classify(a[i], row_b, d);
    } else if (is_failure(row_b.status)) {
      d.new_failures.push_back({Row{}, row_b, "new row, status " + row_b.status, false});
    } else {
      d.appeared.push_back(row_b);
    }
  }
  for (size_t i = 0; i < a.size(); ++i)
    if (!matched[i]) d.vanished.push_back(a[i]);
  return d;
}

}  // namespace demcheck
