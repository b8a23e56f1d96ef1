// Renderings of the history for people: a run diff as terminal text or Markdown, the list of runs.
#include "harness/history/history.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demcheck {
namespace {

// Statuses in the order the run list shows them; others follow alphabetically.
const std::vector<std::string> status_order = {
    "pass", "fail", "failed", "expected_divergence", "info", "unavailable"};

// A section of the diff: its title and its changes (or plain rows, for appeared / vanished).
struct Section {
  const char* title;
  const std::vector<RowChange>* changes = nullptr;
  const std::vector<Row>* rows = nullptr;
  size_t size() const { return changes ? changes->size() : rows->size(); }
};

std::vector<Section> sections(const RunDiff& d) {
  return {{"moved", &d.moved, nullptr},      {"new failures", &d.new_failures, nullptr},
          {"fixed", &d.fixed, nullptr},      {"lost", &d.lost, nullptr},
          {"gained", &d.gained, nullptr},    {"appeared", nullptr, &d.appeared},
          {"vanished", nullptr, &d.vanished}};
}

std::string value_text(double x) { return std::isnan(x) ? "n/a" : fmt::format("{:.6g}", x); }

// Two values with 6 significant digits, or in full when those would look the same.
std::pair<std::string, std::string> value_pair(double a, double b) {
  std::string ta = value_text(a), tb = value_text(b);
  if (ta == tb && a != b && std::isfinite(a) && std::isfinite(b))
    return {fmt::format("{}", a), fmt::format("{}", b)};
  return {ta, tb};
}

std::string row_label(const Row& r) {
  return r.test + " " + r.case_label + " " + r.model + " " + code_label(r.code, r.variant) + " " +
         r.metric + " " + r.reference;
}

std::string summary(const RunDiff& d) {
  std::string out;
  for (const Section& s : sections(d)) out += fmt::format("{} {}, ", s.title, s.size());
  return out + fmt::format("unchanged {}, info rows changed {}", d.unchanged, d.moved_info);
}

// A Markdown table cell: no pipes or line breaks inside.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|')
      out += "\\|";
    else if (ch == '\n' || ch == '\r')
      out += ' ';
    else
      out += ch;
  }
  return out;
}

std::string row_cells(const Row& r) {
  return "| " + cell(r.test) + " | " + cell(r.case_label) + " | " + cell(r.model) + " | " +
         cell(code_label(r.code, r.variant)) + " | " + cell(r.metric) + " | " + cell(r.reference);
}

}  // namespace

std::string diff_text(const RunDiff& d, long run_a, long run_b) {
  std::ostringstream out;
  out << "run " << run_a << " -> run " << run_b << ": "
      << (d.regression() ? "REGRESSION" : "no regression") << "\n  " << summary(d) << "\n";
  for (const Section& s : sections(d)) {
    if (s.size() == 0) continue;
    out << "\n" << s.title << " (" << s.size() << "):\n";
    if (s.changes)
      for (const RowChange& c : *s.changes) {
        auto [va, vb] = value_pair(c.before.value, c.after.value);
        out << "  " << row_label(c.after) << ": " << (c.has_before ? va : "(absent)") << " -> "
            << vb << " (" << c.why << ")\n";
      }
    else
      for (const Row& r : *s.rows)
        out << "  " << row_label(r) << ": " << value_text(r.value) << " (" << r.status << ")\n";
  }
  return out.str();
}

std::string diff_markdown(const RunDiff& d, long run_a, long run_b) {
  std::ostringstream out;
  out << "## Run " << run_a << " -> run " << run_b << ": "
      << (d.regression() ? "**regression**" : "no regression") << "\n\n"
      << summary(d) << "\n";
  for (const Section& s : sections(d)) {
    if (s.size() == 0) continue;
    out << "\n### " << s.title << " (" << s.size() << ")\n\n";
    if (s.changes) {
      out << "| test | case | model | code | metric | reference | run " << run_a << " | run "
          << run_b << " | why |\n|---|---|---|---|---|---|---|---|---|\n";
      for (const RowChange& c : *s.changes) {
        auto [va, vb] = value_pair(c.before.value, c.after.value);
        out << row_cells(c.after) << " | " << (c.has_before ? va : "(absent)") << " | " << vb
            << " | " << cell(c.why) << " |\n";
      }
    } else {
      out << "| test | case | model | code | metric | reference | value | status | note |\n"
             "|---|---|---|---|---|---|---|---|---|\n";
      for (const Row& r : *s.rows)
        out << row_cells(r) << " | " << value_text(r.value) << " | " << r.status << " | "
            << cell(r.note) << " |\n";
    }
  }
  return out.str();
}

std::string history_text(const std::vector<RunSummary>& runs) {
  if (runs.empty()) return "no runs stored\n";
  size_t host_width = 4, kind_width = 4;
  for (const RunSummary& r : runs) {
    host_width = std::max(host_width, r.info.host.size());
    kind_width = std::max(kind_width, r.info.kind.size());
  }
  std::ostringstream out;
  out << fmt::format("{:>5}  {:<20}  {:<12}  {:<{}}  {:<{}}  {:>9}  counts\n", "id", "started_at",
                     "commit", "host", host_width, "kind", kind_width, "wall s");
  for (const RunSummary& r : runs) {
    std::string counts;
    auto add = [&](const std::string& status, int n) {
      if (!counts.empty()) counts += ", ";
      counts += status + " " + std::to_string(n);
    };
    for (const std::string& status : status_order)
      if (auto it = r.counts_by_status.find(status); it != r.counts_by_status.end())
        add(status, it->second);
    for (const auto& [status, n] : r.counts_by_status)
      if (std::find(status_order.begin(), status_order.end(), status) == status_order.end())
        add(status, n);
    out << fmt::format("{:>5}  {:<20}  {:<12}  {:<{}}  {:<{}}  {:>9.1f}  {}\n", r.id,
                       r.info.started_at, r.info.commit.substr(0, 12), r.info.host, host_width,
                       r.info.kind, kind_width, r.info.wall_seconds,
                       counts.empty() ? "no rows" : counts);
  }
  return out.str();
}

}  // namespace demcheck
