#include "harness/report/parameters.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "demcheck/core/file_io.h"
#include "demcheck/core/results.h"
#include "harness/report/report.h"

namespace demcheck {

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double number_of(const nlohmann::json& j) { return j.is_null() ? kNaN : j.get<double>(); }

std::size_t name_order(const std::string& name) {
  for (std::size_t k = 0; k < std::size(kGivenParameterNames); ++k)
    if (kGivenParameterNames[k] == name) return k;
  return std::size(kGivenParameterNames);
}

const GivenParameter* find(const ParameterEntry& e, const std::string& contact, const std::string& name) {
  for (const GivenParameter& p : e.given)
    if (p.contact == contact && p.name == name) return &p;
  return nullptr;
}

struct Cell {
  const GivenParameter* parameter = nullptr;
  bool marked = false;
};

struct TableRow {
  std::string contact, name, definition;
  std::vector<Cell> cells;  // one per code
};

struct Difference {
  std::string code, contact, name;
  int differing = 0, compared = 0;
  double largest = 0.0;      // the signed relative difference (value - solver) / |solver| of largest size
  double value = 0.0, solver = 0.0;
  std::string at_case;
};

struct Table {
  std::string test, scenario, model, first_case;
  std::vector<std::string> codes;  // labels, the solver first
  std::vector<TableRow> rows;
  std::vector<Difference> differences;
};

std::vector<Table> build_tables(const std::vector<ParameterEntry>& entries) {
  std::vector<Table> tables;
  std::vector<std::vector<const ParameterEntry*>> members;
  for (const ParameterEntry& e : entries) {
    std::size_t t = 0;
    while (t < tables.size() && !(tables[t].scenario == e.scenario && tables[t].test == e.test && tables[t].model == e.model)) ++t;
    if (t == tables.size()) {
      tables.push_back({e.test, e.scenario, e.model, "", {"solver"}, {}, {}});
      members.emplace_back();
    }
    members[t].push_back(&e);
  }
  for (std::size_t t = 0; t < tables.size(); ++t) {
    Table& table = tables[t];
    std::vector<std::string> cases;
    std::vector<std::string> contacts;
    std::map<std::pair<std::string, std::string>, const ParameterEntry*> by_case_code;
    for (const ParameterEntry* e : members[t]) {
      const std::string label = code_label(e->code, e->variant);
      if (std::find(table.codes.begin(), table.codes.end(), label) == table.codes.end()) table.codes.push_back(label);
      if (std::find(cases.begin(), cases.end(), e->case_label) == cases.end()) cases.push_back(e->case_label);
      for (const GivenParameter& p : e->given)
        if (std::find(contacts.begin(), contacts.end(), p.contact) == contacts.end()) contacts.push_back(p.contact);
      by_case_code[{e->case_label, label}] = e;
    }
    for (const std::string& c : cases)
      if (by_case_code.count({c, "solver"})) {
        table.first_case = c;
        break;
      }
    if (table.first_case.empty() && !cases.empty()) table.first_case = cases.front();
    auto entry = [&](const std::string& c, const std::string& code) -> const ParameterEntry* {
      const auto it = by_case_code.find({c, code});
      return it == by_case_code.end() ? nullptr : it->second;
    };
    for (const std::string& contact : contacts) {
      std::vector<std::string> names;
      for (const ParameterEntry* e : members[t])
        for (const GivenParameter& p : e->given)
          if (p.contact == contact && std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
      std::stable_sort(names.begin(), names.end(),
                       [](const std::string& a, const std::string& b) { return name_order(a) < name_order(b); });
      for (const std::string& name : names) {
        TableRow row{contact, name, "", {}};
        const ParameterEntry* solver_first = entry(table.first_case, "solver");
        const GivenParameter* solver_p = solver_first ? find(*solver_first, contact, name) : nullptr;
        for (const std::string& code : table.codes) {
          Cell cell;
          if (const ParameterEntry* e = entry(table.first_case, code)) cell.parameter = find(*e, contact, name);
          if (cell.parameter && row.definition.empty()) row.definition = cell.parameter->definition;
          if (cell.parameter && solver_p && code != "solver")
            cell.marked = differs_from_solver(cell.parameter->normalised, solver_p->normalised);
          row.cells.push_back(cell);
        }
        table.rows.push_back(row);
        // The whole sweep: every case where both the code and the solver have a value.
        for (const std::string& code : table.codes) {
          if (code == "solver") continue;
          Difference d;
          d.code = code;
          d.contact = contact;
          d.name = name;
          double largest_abs = -1.0;
          for (const std::string& c : cases) {
            const ParameterEntry* ce = entry(c, code);
            const ParameterEntry* se = entry(c, "solver");
            if (!ce || !se) continue;
            const GivenParameter* cp = find(*ce, contact, name);
            const GivenParameter* sp = find(*se, contact, name);
            if (!cp || !sp || std::isnan(cp->normalised) || std::isnan(sp->normalised)) continue;
            ++d.compared;
            if (!differs_from_solver(cp->normalised, sp->normalised)) continue;
            ++d.differing;
            const double relative = sp->normalised == 0.0
                                        ? std::numeric_limits<double>::infinity() * (cp->normalised > 0 ? 1 : -1)
                                        : (cp->normalised - sp->normalised) / std::abs(sp->normalised);
            if (std::abs(relative) > largest_abs) {
              largest_abs = std::abs(relative);
              d.largest = relative;
              d.value = cp->normalised;
              d.solver = sp->normalised;
              d.at_case = c;
            }
          }
          if (d.differing > 0) table.differences.push_back(d);
        }
      }
    }
  }
  return tables;
}

std::string cell_text(const Cell& cell) {
  if (!cell.parameter) return "";
  if (std::isnan(cell.parameter->normalised)) return "n/a";
  return format_number(cell.parameter->normalised) + (cell.marked ? " ≠" : "");
}

std::string difference_text(const Difference& d) {
  const std::string size =
      std::isinf(d.largest) ? fmt::format("{} where the solver's is 0", format_number(d.value))
                            : fmt::format("{:+.4g}% from the solver's ({} against {})", 100.0 * d.largest,
                                          format_number(d.value), format_number(d.solver));
  const std::string where = d.differing == d.compared ? fmt::format("every case ({})", d.compared)
                                                      : fmt::format("{} of {} cases", d.differing, d.compared);
  return fmt::format("{} {} {} is {} in {}, largest at {}", d.code, d.contact, d.name, size, where, d.at_case);
}

// A Markdown table cell: '|' escaped.
std::string md_cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string keyword_text(const Cell& cell) {
  if (!cell.parameter) return "";
  const GivenParameter& p = *cell.parameter;
  return p.code_keyword + " = " + (std::isnan(p.value) ? std::string("-") : format_number(p.value)) + " " + p.unit;
}

}  // namespace

bool differs_from_solver(double value, double solver) {
  if (std::isnan(value) || std::isnan(solver)) return false;
  return std::abs(value - solver) > kGivenRelativeTolerance * std::max(std::abs(value), std::abs(solver));
}

std::vector<ParameterEntry> collect_parameters(const std::vector<Scenario>& scenarios,
                                               const std::vector<std::vector<CodeResults>>& matrix,
                                               const std::vector<RecordedGiven>& recorded) {
  std::vector<ParameterEntry> entries;
  for (std::size_t si = 0; si < scenarios.size() && si < matrix.size(); ++si) {
    const Scenario& s = scenarios[si];
    const std::string file = fs::path(s.source_file).filename().string();
    for (std::size_t k = 0; k < s.cases.size(); ++k) {
      const Case& c = s.cases[k];
      const std::string model = to_string(c.model);
      for (const CodeResults& code : matrix[si]) {
        if (k >= code.results.size() || code.results[k].run.given.empty()) continue;
        entries.push_back({s.test, file, c.label, model, code.code, code.variant, code.results[k].run.given});
      }
      for (const RecordedGiven& r : recorded)
        for (const RecordedCase& rc : r.cases)
          if (!rc.given.empty() && rc.test == c.test && rc.case_label == c.label && rc.model == model)
            entries.push_back({s.test, file, c.label, model, r.code, rc.variant, rc.given});
    }
  }
  return entries;
}

nlohmann::json parameters_to_json(const std::vector<ParameterEntry>& entries) {
  nlohmann::json out = nlohmann::json::array();
  for (const ParameterEntry& e : entries) {
    nlohmann::json given = nlohmann::json::array();
    for (const GivenParameter& p : e.given)
      given.push_back({{"contact", p.contact}, {"name", p.name}, {"code_keyword", p.code_keyword},
                       {"value", number(p.value)}, {"unit", p.unit}, {"normalised", number(p.normalised)},
                       {"definition", p.definition}});
    out.push_back({{"test", e.test}, {"scenario", e.scenario}, {"case", e.case_label}, {"model", e.model},
                   {"code", e.code}, {"variant", e.variant}, {"given", given}});
  }
  return out;
}

std::vector<ParameterEntry> parameters_from_json(const nlohmann::json& j) {
  std::vector<ParameterEntry> entries;
  for (const nlohmann::json& e : j) {
    ParameterEntry entry{e.at("test").get<std::string>(), e.at("scenario").get<std::string>(),
                         e.at("case").get<std::string>(), e.at("model").get<std::string>(),
                         e.at("code").get<std::string>(), e.at("variant").get<std::string>(), {}};
    for (const nlohmann::json& p : e.at("given"))
      entry.given.push_back({p.at("contact").get<std::string>(), p.at("name").get<std::string>(),
                             p.at("code_keyword").get<std::string>(), number_of(p.at("value")),
                             p.at("unit").get<std::string>(), number_of(p.at("normalised")),
                             p.at("definition").get<std::string>()});
    entries.push_back(std::move(entry));
  }
  return entries;
}

void write_parameters_json(const std::vector<ParameterEntry>& entries, const std::string& dir) {
  write_file_atomically((fs::path(dir) / "parameters.json").string(), parameters_to_json(entries).dump(1) + "\n");
}

std::vector<ParameterEntry> read_parameters_json(const std::string& dir) {
  const fs::path path = fs::path(dir) / "parameters.json";
  if (!fs::exists(path)) return {};
  std::ifstream in(path);
  return parameters_from_json(nlohmann::json::parse(in));
}

std::string parameters_markdown(const std::vector<ParameterEntry>& entries) {
  const std::vector<Table> tables = build_tables(entries);
  if (tables.empty()) return "";
  std::string md = fmt::format(
      "## What each code was given\n\nEvery contact parameter normalised to one definition (parameters.json, "
      "docs/report-data.md); `≠` marks a value more than {:g} relative from the solver's.\n\n",
      kGivenRelativeTolerance);
  for (const Table& t : tables) {
    md += fmt::format("### {} ({}), {}, case {}\n\n| contact | parameter |", t.test, t.scenario, t.model, t.first_case);
    for (const std::string& code : t.codes) md += " " + code + " |";
    md += " definition |\n|---|---|";
    for (std::size_t k = 0; k < t.codes.size(); ++k) md += "---|";
    md += "---|\n";
    for (const TableRow& r : t.rows) {
      md += "| " + md_cell(r.contact) + " | " + r.name + " |";
      for (const Cell& c : r.cells) md += " " + cell_text(c) + " |";
      md += " " + md_cell(r.definition) + " |\n";
    }
    md += "\n";
    if (t.differences.empty()) md += "No code differs from the solver in any case of this scenario.\n\n";
    else {
      md += "Differences from the solver over every case of the scenario:\n\n";
      for (const Difference& d : t.differences) {
        md += "- ";
        md += difference_text(d);
        md += "\n";
      }
      md += "\n";
    }
  }
  return md;
}

std::string parameters_html(const std::vector<ParameterEntry>& entries) {
  const std::vector<Table> tables = build_tables(entries);
  if (tables.empty()) return "";
  std::string out = "<section id=\"parameters\">\n<h2>What each code was given</h2>\n<p>Every contact parameter "
                    "normalised to one definition (parameters.json); a cell's title gives the code's own keyword, "
                    "value and unit. <b>&ne;</b> marks a value more than " +
                    fmt::format("{:g}", kGivenRelativeTolerance) + " relative from the solver's.</p>\n";
  for (const Table& t : tables) {
    out += "<h3>" + escape_markup(fmt::format("{} ({}), {}, case {}", t.test, t.scenario, t.model, t.first_case)) +
           "</h3>\n<table class=\"num\">\n<tr><th>contact<th>parameter";
    for (const std::string& code : t.codes) out += "<th>" + escape_markup(code);
    out += "<th>definition</tr>\n";
    for (const TableRow& r : t.rows) {
      out += "<tr><td>" + escape_markup(r.contact) + "<td>" + escape_markup(r.name);
      for (const Cell& c : r.cells) {
        std::string text = cell_text(c);
        out += "<td title=\"" + escape_markup(keyword_text(c)) + "\"" + (c.marked ? " class=\"differs\"" : "") + ">" +
               escape_markup(text);
      }
      out += "<td>" + escape_markup(r.definition) + "</tr>\n";
    }
    out += "</table>\n";
    if (t.differences.empty()) out += "<p>No code differs from the solver in any case of this scenario.</p>\n";
    else {
      out += "<ul>\n";
      for (const Difference& d : t.differences) out += "<li>" + escape_markup(difference_text(d)) + "</li>\n";
      out += "</ul>\n";
    }
  }
  return out + "</section>\n";
}

}  // namespace demcheck
