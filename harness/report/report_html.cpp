// index.html: the report that opens from disk. Inline CSS, no script, no network; pictures are
// referenced relatively (plots/<file>.png). Every row appears exactly once, as <tr class="s-STATUS">:
// the asserted and notable rows in each test's main table, the info rows in a collapsed <details>.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "demcheck/core/file_io.h"
#include "harness/report/report.h"
#include "harness/report/parameters.h"

namespace demcheck {

namespace {

namespace fs = std::filesystem;

// The statuses in the order the summary shows them.
const std::vector<std::string> kStatuses = {"pass", "fail", "expected_divergence", "unavailable", "failed", "info"};

constexpr const char* kStyle = R"(
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#1d1d1d;
  margin:1.2em auto;max-width:1500px;padding:0 1em}
h1{font-size:1.5em;margin:.2em 0}h2{font-size:1.25em;margin:1.6em 0 .4em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:12px;margin:.4em 0}
th,td{border:1px solid #d8d8d8;padding:2px 5px;text-align:left;vertical-align:top}
th{background:#f0f0f0}
.num td,.num th{text-align:right}.num td:first-child,.num th:first-child{text-align:left}
.rows td:nth-child(5),.rows td:nth-child(6),.rows td:nth-child(8),.rows td:nth-child(9),.rows td:nth-child(10){
  text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
.rows td:last-child{max-width:48em}
.codes td:nth-child(2),.codes td:last-child{text-align:left}
tr.s-pass td{background:#edf8ea}tr.s-fail td{background:#fbdcda}
tr.s-failed td{background:#f5b9b4;font-weight:600}
tr.s-expected_divergence td{background:#fff3d1}tr.s-unavailable td{color:#666;background:#f4f4f4}
td.differs{background:#fff3d1}
.warn{background:#fff3d1;border-left:4px solid #d9a200;padding:.35em .8em;margin:.5em 0}
.bad{background:#fbdcda;border-left:4px solid #c62828;padding:.35em .8em;margin:.5em 0}
.run{color:#444}
figure{display:inline-block;vertical-align:top;margin:.4em .8em .8em 0;max-width:100%}
figure img{max-width:100%;height:auto;border:1px solid #e4e4e4}
figcaption{font-size:12px;color:#333;max-width:1100px}
details{margin:.5em 0}summary{cursor:pointer;color:#0b57a4}
ol.notes{font-size:12px;color:#333}
)";

int attention_rank(const std::string& status) {  // the main table: what needs a look first
  if (status == "failed") return 0;
  if (status == "fail") return 1;
  if (status == "expected_divergence") return 2;
  if (status == "unavailable") return 3;
  if (status == "pass") return 4;
  return 5;
}

std::string status_class(const std::string& status) {
  std::string out = "s-";
  for (const char c : status)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return status.empty() ? "s-none" : out;
}

std::string seconds(double s) { return fmt::format("{:.1f} s", s); }

struct Picture {
  std::string file, title, caption;
};

// DIR/plots/manifest.json, with every listed file checked to exist under DIR.
struct Manifest {
  bool present = false;
  std::string problem;  // why it could not be read
  std::string error;    // plot.py's own "error"
  std::map<std::string, std::vector<Picture>> pictures;
  std::map<std::string, std::vector<std::string>> missing;
  std::vector<std::string> tests;  // in manifest order
};

bool safe_relative_path(const std::string& file) {
  return !file.empty() && file.front() != '/' && file.find("..") == std::string::npos &&
         file.find('\\') == std::string::npos && file.find(':') == std::string::npos;
}

Manifest read_manifest(const fs::path& dir) {
  Manifest m;
  const fs::path path = dir / "plots" / "manifest.json";
  std::ifstream in(path);
  if (!in) return m;
  m.present = true;
  const auto note_test = [&](const std::string& test) {
    if (std::find(m.tests.begin(), m.tests.end(), test) == m.tests.end()) m.tests.push_back(test);
  };
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    m.error = j.value("error", "");
    for (const nlohmann::json& p : j.value("plots", nlohmann::json::array())) {
      const std::string test = p.value("test", "");
      const std::string file = p.value("file", "");
      note_test(test);
      if (!safe_relative_path(file)) {
        m.missing[test].push_back("the manifest names an unusable file path '" + file + "'");
      } else if (!fs::is_regular_file(dir / file)) {
        m.missing[test].push_back("the manifest lists " + file + ", which does not exist");
      } else {
        m.pictures[test].push_back({file, p.value("title", ""), p.value("caption", "")});
      }
    }
    for (const nlohmann::json& x : j.value("missing", nlohmann::json::array())) {
      const std::string test = x.value("test", "");
      note_test(test);
      m.missing[test].push_back(x.value("reason", ""));
    }
  } catch (const nlohmann::json::exception& e) {
    m.problem = path.string() + " cannot be read: " + e.what();
  }
  return m;
}

std::string row_html(const Row& r, const std::string& note_cell) {
  std::string tol = format_number(r.tol);
  if (!tol.empty() && !r.tol_kind.empty()) tol += " " + r.tol_kind;
  std::string out = "<tr class=\"" + status_class(r.status) + "\">";
  for (const std::string& cell :
       {escape_markup(r.case_label), escape_markup(r.model), escape_markup(code_label(r.code, r.variant)),
        escape_markup(r.metric), format_number(r.value), format_number(r.expected), escape_markup(r.reference),
        format_number(r.abs_err), format_number(r.rel_err), escape_markup(tol), escape_markup(r.status), note_cell})
    out += "<td>" + cell;
  return out + "</tr>\n";
}

constexpr const char* kRowsHeader =
    "<tr><th>case<th>model<th>code<th>metric<th>value<th>expected<th>reference<th>abs_err<th>rel_err<th>tol"
    "<th>status<th>note</tr>\n";

std::string counts_text(const std::map<std::string, int>& counts) {
  std::string out;
  for (const std::string& s : kStatuses)
    if (counts.count(s)) out += (out.empty() ? "" : " · ") + fmt::format("{} {}", counts.at(s), s);
  for (const auto& [s, n] : counts)
    if (std::find(kStatuses.begin(), kStatuses.end(), s) == kStatuses.end())
      out += (out.empty() ? "" : " · ") + fmt::format("{} {}", n, escape_markup(s));
  return out;
}

std::string pictures_html(const std::string& test, const Manifest& manifest, const PlotOutcome& plots) {
  std::string out;
  if (const auto it = manifest.pictures.find(test); it != manifest.pictures.end())
    for (const Picture& p : it->second)
      out += "<figure><img src=\"" + escape_markup(p.file) + "\" alt=\"" + escape_markup(p.title) +
             "\" loading=\"lazy\"><figcaption><b>" + escape_markup(p.title) + ".</b> " + escape_markup(p.caption) +
             "</figcaption></figure>\n";
  if (const auto it = manifest.missing.find(test); it != manifest.missing.end())
    for (const std::string& reason : it->second)
      out += "<p class=\"warn\">Picture missing: " + escape_markup(reason) + "</p>\n";
  if (out.empty())
    out = plots.drawn ? "<p class=\"warn\">Picture missing: plot.py drew no picture for this test.</p>\n"
                      : "<p class=\"warn\">Pictures missing: " + escape_markup(plots.reason) + "</p>\n";
  return out;
}

// One test: counts, pictures, the main table, and the info rows collapsed with their notes as
// numbered footnotes (a few hundred distinct notes over thousands of rows).
std::string test_section(std::size_t number, const std::string& test, const std::vector<const Row*>& rows,
                         const Manifest& manifest, const PlotOutcome& plots) {
  std::map<std::string, int> counts;
  for (const Row* r : rows) ++counts[r->status];
  const std::string id = fmt::format("t{}", number);
  std::string out = "<section id=\"" + id + "\">\n<h2>" + fmt::format("{}. ", number) + escape_markup(test) +
                    "</h2>\n<p>" + counts_text(counts) + "</p>\n" + pictures_html(test, manifest, plots);

  std::vector<const Row*> main, info;
  for (const Row* r : rows) (r->status == "info" ? info : main).push_back(r);
  std::stable_sort(main.begin(), main.end(), [](const Row* a, const Row* b) {
    return attention_rank(a->status) < attention_rank(b->status);
  });
  if (!main.empty()) {
    out += "<table class=\"rows\">\n" + std::string(kRowsHeader);
    for (const Row* r : main) out += row_html(*r, escape_markup(r->note));
    out += "</table>\n";
  } else {
    out += "<p>No asserted rows: every row of this test is reported only (info).</p>\n";
  }
  if (!info.empty()) {
    std::map<std::string, std::size_t> note_number;
    std::vector<const std::string*> notes;
    std::string table;
    for (const Row* r : info) {
      std::string cell;
      if (!r->note.empty()) {
        auto [it, added] = note_number.emplace(r->note, notes.size() + 1);
        if (added) notes.push_back(&r->note);
        cell = fmt::format("<a href=\"#{}n{}\">[{}]</a>", id, it->second, it->second);
      }
      table += row_html(*r, cell);
    }
    out += fmt::format("<details><summary>{} info rows (reported, not asserted)</summary>\n", info.size()) +
           "<table class=\"rows\">\n" + kRowsHeader + table + "</table>\n";
    if (!notes.empty()) {
      out += "<p>Notes of the info rows:</p>\n<ol class=\"notes\">\n";
      for (std::size_t k = 0; k < notes.size(); ++k)
        out += fmt::format("<li id=\"{}n{}\">", id, k + 1) + escape_markup(*notes[k]) + "</li>\n";
      out += "</ol>\n";
    }
    out += "</details>\n";
  }
  return out + "</section>\n";
}

// The run, the codes (version, wall time, counts by status) and the tests with their counts.
std::string summary(const std::vector<Row>& rows, const RunInfo& info, const PlotOutcome& plots,
                    const Manifest& manifest, const std::vector<std::string>& tests,
                    const std::map<std::string, std::map<std::string, int>>& per_test) {
  std::string out = "<h1>demcheck report</h1>\n<p class=\"run\">" + escape_markup(info.kind.empty() ? "run" : info.kind) +
                    " started " + escape_markup(info.started_at) + " · commit <code>" + escape_markup(info.commit) +
                    "</code> · host " + escape_markup(info.host) + " · wall time " + seconds(info.wall_seconds) +
                    fmt::format(" · {} rows", rows.size()) + "</p>\n";

  int problems = 0;
  for (const Row& r : rows) problems += (r.status == "fail" || r.status == "failed") ? 1 : 0;
  out += problems == 0 ? "<p>No row is <b>fail</b> or <b>failed</b>.</p>\n"
                       : fmt::format("<p class=\"bad\">{} rows are <b>fail</b> or <b>failed</b>.</p>\n", problems);
  if (!plots.drawn)
    out += "<p class=\"warn\">Pictures are missing: " + escape_markup(plots.reason) + "</p>\n";
  else
    out += "<p>Pictures drawn by <code>reports/plot.py</code> in " + seconds(plots.seconds) + ".</p>\n";
  if (!manifest.problem.empty()) out += "<p class=\"warn\">" + escape_markup(manifest.problem) + "</p>\n";
  else if (plots.drawn && !manifest.present)
    out += "<p class=\"warn\">Pictures are missing: plots/manifest.json is not there.</p>\n";
  if (!manifest.error.empty() && manifest.error != plots.reason)
    out += "<p class=\"warn\">plot.py: " + escape_markup(manifest.error) + "</p>\n";

  // Codes: RunInfo's order, each followed by the labels of its code found only in the rows (Chrono's
  // recorded variants), then any other label. Those rows show their code's version, not a wall time.
  std::map<std::string, std::map<std::string, int>> per_code;
  std::vector<std::string> row_labels;
  std::map<std::string, std::string> code_of_label;
  for (const Row& r : rows) {
    const std::string label = code_label(r.code, r.variant);
    if (!per_code.count(label)) row_labels.push_back(label), code_of_label[label] = r.code;
    ++per_code[label][r.status];
  }
  struct CodeLine {
    std::string label;
    const CodeInfo* info = nullptr;
    bool own = false;  // info is this label's own (else its code's)
  };
  std::vector<CodeLine> lines;
  std::set<std::string> listed;
  for (const CodeInfo& c : info.codes) {
    const std::string label = code_label(c.code, c.variant);
    if (!listed.insert(label).second) continue;
    lines.push_back({label, &c, true});
    if (!c.variant.empty()) continue;
    for (const std::string& other : row_labels)
      if (code_of_label[other] == c.code && !listed.count(other)) {
        const bool own_entry = std::any_of(info.codes.begin(), info.codes.end(), [&](const CodeInfo& x) {
          return code_label(x.code, x.variant) == other;
        });
        if (!own_entry) listed.insert(other), lines.push_back({other, &c, false});
      }
  }
  for (const std::string& label : row_labels)
    if (listed.insert(label).second) lines.push_back({label, nullptr, false});

  std::string head = "<tr><th>code<th>version<th>wall time";
  for (const std::string& s : kStatuses) head += "<th>" + s;
  head += "<th>total<th>about</tr>\n";
  out += "<h2 id=\"codes\">Codes</h2>\n<table class=\"num codes\">\n" + head;
  std::map<std::string, int> totals;
  for (const CodeLine& line : lines) {
    const CodeInfo* c = line.info;
    const std::map<std::string, int>& counts = per_code[line.label];
    int total = 0;
    for (const auto& [s, n] : counts) total += n, totals[s] += n;
    const bool no_time = c == nullptr || !line.own || (!c->missing.empty() && c->wall_seconds == 0.0);
    out += "<tr><td>" + escape_markup(line.label) + "<td>" +
           escape_markup(c == nullptr ? "" : (c->version.empty() ? "unknown" : c->version)) + "<td>" +
           (no_time ? "" : seconds(c->wall_seconds));
    for (const std::string& s : kStatuses) out += "<td>" + (counts.count(s) ? std::to_string(counts.at(s)) : "");
    std::string about;
    if (c != nullptr && line.own) about = escape_markup(c->description);
    if (c != nullptr && !line.own) about = "variant of " + escape_markup(c->code);
    if (c != nullptr && !c->missing.empty())
      about += (about.empty() ? "" : "; ") + ("<b>missing:</b> " + escape_markup(c->missing));
    out += "<td>" + std::to_string(total) + "<td>" + about + "</tr>\n";
  }
  out += "<tr><th>all<th><th>" + seconds(info.wall_seconds);
  for (const std::string& s : kStatuses) out += "<th>" + (totals.count(s) ? std::to_string(totals[s]) : "");
  out += fmt::format("<th>{}<th></tr>\n</table>\n", rows.size());

  out += "<h2 id=\"tests\">Tests</h2>\n<table class=\"num\">\n<tr><th>test";
  for (const std::string& s : kStatuses) out += "<th>" + s;
  out += "<th>pictures</tr>\n";
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const std::map<std::string, int>& counts = per_test.at(tests[k]);
    out += fmt::format("<tr><td><a href=\"#t{}\">", k + 1) + escape_markup(tests[k]) + "</a>";
    for (const std::string& s : kStatuses) out += "<td>" + (counts.count(s) ? std::to_string(counts.at(s)) : "");
    const auto it = manifest.pictures.find(tests[k]);
    out += "<td>" + std::to_string(it == manifest.pictures.end() ? 0 : it->second.size()) + "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace

void write_index_html(const std::vector<Row>& rows, const RunInfo& info, const PlotOutcome& plots,
                      const std::string& dir) {
  const Manifest manifest = read_manifest(dir);
  std::vector<std::string> tests;
  std::map<std::string, std::vector<const Row*>> by_test;
  std::map<std::string, std::map<std::string, int>> per_test;
  for (const Row& r : rows) {
    if (!by_test.count(r.test)) tests.push_back(r.test);
    by_test[r.test].push_back(&r);
    ++per_test[r.test][r.status];
  }
  std::string out;
  out.reserve(rows.size() * 260 + 16384);
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>demcheck report " +
         escape_markup(info.started_at) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  out += summary(rows, info, plots, manifest, tests, per_test);
  for (std::size_t k = 0; k < tests.size(); ++k)
    out += test_section(k + 1, tests[k], by_test[tests[k]], manifest, plots);

  // What each code was given (DIR/parameters.json, when the run wrote one).
  try {
    out += parameters_html(read_parameters_json(dir));
  } catch (const std::exception& e) {
    out += "<p class=\"warn\">parameters.json: " + escape_markup(e.what()) + "</p>\n";
  }

  // Pictures of tests without rows (data kept for a test that produced none): still shown.
  std::string others;
  for (const std::string& test : manifest.tests) {
    if (by_test.count(test)) continue;
    others += "<h3>" + escape_markup(test) + "</h3>\n" + pictures_html(test, manifest, plots);
  }
  if (!others.empty()) out += "<section id=\"other\">\n<h2>Other pictures</h2>\n" + others + "</section>\n";
  out += "</body>\n</html>\n";
  write_file_atomically((fs::path(dir) / "index.html").string(), out);
}

PlotOutcome write_report(const std::vector<Row>& rows, const RunInfo& info, const std::string& dir,
                         const std::string& script, double plot_timeout_seconds) {
  const PlotOutcome plots = draw_plots(dir, script, plot_timeout_seconds);
  write_junit_xml(rows, info, (fs::path(dir) / "junit.xml").string());
  write_index_html(rows, info, plots, dir);
  return plots;
}

}  // namespace demcheck
