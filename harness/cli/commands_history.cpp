// `demcheck history`, `diff` and `report --run`: read stored runs back; nothing is simulated.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "harness/cli/commands.h"
#include "demcheck/core/file_io.h"
#include "harness/history/history.h"
#include "harness/report/report.h"
#include "harness/report/report_data.h"
#include "harness/report/results_io.h"

namespace demcheck {

namespace {

// A stored run as a report folder: its kept files, results.json/md and run.json (no pictures yet).
void restore_run(const HistoryDb& db, long id, const std::vector<Row>& rows, const std::string& dir,
                 const std::string& title) {
  const std::filesystem::path root(dir);
  std::filesystem::create_directories(root);
  for (const StoredFile& f : db.files(id)) {
    const std::filesystem::path target = root / f.path;
    // Stored paths are relative and stay below the folder (a foreign database cannot write elsewhere).
    if (std::filesystem::path(f.path).is_absolute() || f.path.find("..") != std::string::npos)
      throw HistoryError(fmt::format("{}: run {} keeps a file with an unsafe path '{}'", db.path(), id, f.path));
    std::filesystem::create_directories(target.parent_path());
    write_file_atomically(target.string(), f.content);
  }
  write_results_json(rows, (root / "results.json").string());
  write_results_md(rows, (root / "results.md").string(), title);
  write_run_json(db.run(id).info, rows, dir);
}

std::string image_cell(const std::string& prefix, const std::string& file) {
  return fmt::format("<td><img src=\"{}/{}\" alt=\"{}\" style=\"max-width:100%\"></td>", escape_markup(prefix),
                     escape_markup(file), escape_markup(file));
}

std::string cells(const Row& r) {
  return "<td>" + escape_markup(r.test) + "</td><td>" + escape_markup(r.case_label) + "</td><td>" +
         escape_markup(r.model) + "</td><td>" + escape_markup(code_label(r.code, r.variant)) + "</td><td>" +
         escape_markup(r.metric) + "</td><td>" + escape_markup(r.reference) + "</td>";
}

constexpr const char* kDiffHeader =
    "<tr><th>test</th><th>case</th><th>model</th><th>code</th><th>metric</th><th>reference</th>";

std::string change_table(const std::string& title, const std::vector<RowChange>& changes) {
  if (changes.empty()) return "";
  std::string html = fmt::format("<h2>{} ({})</h2>\n<table class=\"rows\">{}<th>run A</th><th>run B</th><th>why</th>"
                                 "</tr>\n", escape_markup(title), changes.size(), kDiffHeader);
  for (const RowChange& c : changes)
    html += "<tr>" + cells(c.after) + "<td>" + (c.has_before ? escape_markup(format_number(c.before.value)) : "-") +
            " (" + escape_markup(c.has_before ? c.before.status : "absent") + ")</td><td>" +
            escape_markup(format_number(c.after.value)) + " (" + escape_markup(c.after.status) + ")</td><td>" +
            escape_markup(c.why) + "</td></tr>\n";
  return html + "</table>\n";
}

std::string row_table(const std::string& title, const std::vector<Row>& rows) {
  if (rows.empty()) return "";
  std::string html = fmt::format("<h2>{} ({})</h2>\n<table class=\"rows\">{}<th>value</th><th>status</th></tr>\n",
                                 escape_markup(title), rows.size(), kDiffHeader);
  for (const Row& r : rows)
    html += "<tr>" + cells(r) + "<td>" + escape_markup(format_number(r.value)) + "</td><td>" + escape_markup(r.status) +
            "</td></tr>\n";
  return html + "</table>\n";
}

// The diff page: the summary, one table per non-empty section of RunDiff, then each picture of
// either run side by side (run A left, run B right).
void write_diff_html(const std::string& path, const RunDiff& d, long a, long b, const std::string& folder_a,
                     const std::string& folder_b, const std::vector<std::string>& pictures) {
  const std::string text = diff_text(d, a, b);
  const std::string summary = text.substr(0, text.find("\n\n"));
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>demcheck diff {} {}</title>"
      "<style>body{{font-family:sans-serif;margin:1.5em}}pre{{background:#f6f6f6;padding:1em}}"
      "table.rows{{border-collapse:collapse;font-size:90%}}table.rows td,table.rows th{{border:1px solid #ccc;"
      "padding:2px 6px;text-align:left}}table.pics{{width:100%;table-layout:fixed}}td{{vertical-align:top}}"
      "</style></head><body>\n<h1>demcheck diff: run {} &rarr; run {}</h1>\n<p><strong>{}</strong></p>\n<pre>{}</pre>\n",
      a, b, a, b, d.regression() ? "Regression" : "No regression", escape_markup(summary));
  html += change_table("new failures", d.new_failures) + change_table("moved beyond the tolerance", d.moved) +
          change_table("lost (now unavailable)", d.lost) + change_table("fixed", d.fixed) +
          change_table("gained (now available)", d.gained) + row_table("vanished", d.vanished) +
          row_table("appeared", d.appeared);
  html += fmt::format("<h2>Pictures (run {} left, run {} right)</h2>\n", a, b);
  if (pictures.empty()) html += "<p>No pictures: plot.py drew none for either run.</p>\n";
  for (const std::string& file : pictures)
    html += "<h3>" + escape_markup(file) + "</h3>\n<table class=\"pics\"><tr>" + image_cell(folder_a, file) +
            image_cell(folder_b, file) + "</tr></table>\n";
  html += "</body></html>\n";
  write_file_atomically(path, html);
}

std::vector<std::string> picture_files(const std::string& dir) {
  std::vector<std::string> files;
  const std::filesystem::path plots = std::filesystem::path(dir) / "plots";
  if (std::filesystem::exists(plots))
    for (const auto& entry : std::filesystem::directory_iterator(plots))
      if (entry.path().extension() == ".png") files.push_back("plots/" + entry.path().filename().string());
  return files;
}

}  // namespace

int history_command(const std::string& db_path) {
  try {
    const HistoryDb db(db_path);
    std::cout << history_text(db.list_runs());
  } catch (const HistoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

int diff_command(const std::string& db_path, long run_a, long run_b, const std::string& html_path) {
  try {
    const HistoryDb db(db_path);
    const std::vector<Row> a = db.rows(run_a);
    const std::vector<Row> b = db.rows(run_b);
    const RunDiff d = diff_runs(a, b);
    // The page first: a reader piping the text into `head` must not lose it.
    if (!html_path.empty()) {
      const std::filesystem::path page(html_path);
      const std::filesystem::path folder = page.parent_path() / (page.stem().string() + "_files");
      const std::string name_a = fmt::format("run_{}", run_a), name_b = fmt::format("run_{}", run_b);
      std::vector<std::string> pictures;
      for (const auto& [id, rows, name] : {std::tuple{run_a, &a, name_a}, std::tuple{run_b, &b, name_b}}) {
        const std::string dir = (folder / name).string();
        restore_run(db, id, *rows, dir, fmt::format("# run {}\n", id));
        const PlotOutcome plots = write_report(*rows, db.run(id).info, dir);
        if (!plots.drawn) std::cerr << fmt::format("run {}: pictures missing: {}\n", id, plots.reason);
        for (const std::string& f : picture_files(dir))
          if (std::find(pictures.begin(), pictures.end(), f) == pictures.end()) pictures.push_back(f);
      }
      std::sort(pictures.begin(), pictures.end());
      const std::string prefix = folder.filename().string();
      write_diff_html(html_path, d, run_a, run_b, prefix + "/" + name_a, prefix + "/" + name_b, pictures);
    }
    std::cout << diff_text(d, run_a, run_b);
    if (!html_path.empty()) std::cout << "diff page: " << html_path << "\n";
    return d.regression() ? kExitFail : 0;
  } catch (const HistoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
}

int report_command(const ReportCommandOptions& options) {
  try {
    const HistoryDb db(options.db_path);
    std::vector<Row> rows;
    for (const Row& r : db.rows(options.run)) {
      if (options.only_failing && r.status != "fail" && r.status != "failed") continue;
      if (!options.test.empty() && r.test != options.test) continue;
      if (!options.code.empty() && r.code != options.code && code_label(r.code, r.variant) != options.code) continue;
      rows.push_back(r);
    }
    const std::string dir = options.out_dir.empty() ? fmt::format("reports/run-{}", options.run) : options.out_dir;
    const RunInfo info = db.run(options.run).info;
    std::string title = fmt::format("# demcheck report: run {} ({}, commit {})\n", options.run, info.started_at, info.commit);
    if (options.only_failing || !options.test.empty() || !options.code.empty())
      title += fmt::format("\nFiltered: {}{}{}.\n", options.only_failing ? "failing rows only " : "",
                           options.test.empty() ? "" : "test " + options.test + " ",
                           options.code.empty() ? "" : "code " + options.code);
    restore_run(db, options.run, rows, dir, title);
    const PlotOutcome plots = write_report(rows, info, dir);
    std::cout << fmt::format("run {}: {} rows -> {}/index.html{}\n", options.run, rows.size(), dir,
                             plots.drawn ? "" : " (pictures missing: " + plots.reason + ")");
  } catch (const HistoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

}  // namespace demcheck
