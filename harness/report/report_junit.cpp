// junit.xml: the divergence table as JUnit test results, one <testcase> per row, for CI's test view.
// Also the markup escaping and number format shared with index.html.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "demcheck/core/file_io.h"
#include "harness/report/report.h"

namespace demcheck {

namespace {

constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD, in UTF-8

// The length of the valid UTF-8 sequence at text[i] (1 to 4), or 0 if it is not valid (stray
// continuation byte, truncated or overlong sequence, surrogate, beyond U+10FFFF).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  std::uint32_t code_point = 0;
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) length = 2, code_point = lead & 0x1F;
  else if (lead >= 0xE0 && lead <= 0xEF) length = 3, code_point = lead & 0x0F;
  else if (lead >= 0xF0 && lead <= 0xF4) length = 4, code_point = lead & 0x07;
  else return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code_point = (code_point << 6) | (byte(i + k) & 0x3F);
  }
  const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code_point < smallest[length] || code_point > 0x10FFFF) return 0;
  if (code_point >= 0xD800 && code_point <= 0xDFFF) return 0;    // surrogates
  if (code_point == 0xFFFE || code_point == 0xFFFF) return 0;    // not characters in XML 1.0
  return length;
}

struct SuiteCounts {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
};

bool is_passing(const std::string& status) {
  return status == "pass" || status == "info" || status == "expected_divergence";
}

void count(SuiteCounts& c, const std::string& status) {
  ++c.tests;
  if (status == "fail") ++c.failures;
  else if (status == "unavailable") ++c.skipped;
  else if (!is_passing(status)) ++c.errors;  // "failed", and any status this file does not know
}

std::string precise(double value) { return std::isnan(value) ? "null" : fmt::format("{:.10g}", value); }

std::string attribute(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + escape_markup(value) + "\"";
}

// value, expected, errors and tolerance of a row, on one line.
std::string measurement(const Row& r) {
  std::string text = "value=" + precise(r.value) + " expected=" + precise(r.expected) + " (" + r.reference +
                     ") abs_err=" + precise(r.abs_err) + " rel_err=" + precise(r.rel_err);
  if (!std::isnan(r.tol)) text += " tol=" + precise(r.tol) + " (" + r.tol_kind + ")";
  return text;
}

std::string testcase(const Row& r) {
  const std::string label = code_label(r.code, r.variant);
  std::string out = "<testcase" + attribute("classname", "demcheck." + r.test + "." + label + "." + r.model) +
                    attribute("name", r.case_label + " " + r.metric + " vs " + r.reference);
  if (r.status == "pass" || r.status == "info") return out + "/>\n";
  out += ">\n";
  if (r.status == "fail") {
    out += "<failure" + attribute("type", "fail") +
           attribute("message", measurement(r) + (r.note.empty() ? "" : ": " + r.note)) + ">" +
           escape_markup(measurement(r) + "\n" + r.note) + "</failure>\n";
  } else if (r.status == "unavailable") {
    out += "<skipped" + attribute("message", r.note.empty() ? "unavailable" : r.note) + "/>\n";
  } else if (r.status == "expected_divergence") {
    out += "<system-out>" + escape_markup("expected divergence: " + measurement(r) + "\n" + r.note) +
           "</system-out>\n";
  } else {  // "failed", or an unknown status: the row could not be measured
    const std::string message = r.status == "failed" ? r.note : "unknown status '" + r.status + "': " + r.note;
    out += "<error" + attribute("type", r.status) + attribute("message", message) + ">" +
           escape_markup(message) + "</error>\n";
  }
  return out + "</testcase>\n";
}

std::string properties(const RunInfo& info) {
  std::string out = "<properties>\n";
  const auto property = [&](const std::string& name, const std::string& value) {
    out += "<property" + attribute("name", name) + attribute("value", value) + "/>\n";
  };
  property("kind", info.kind);
  property("commit", info.commit);
  property("started_at", info.started_at);
  for (const CodeInfo& c : info.codes) {
    const std::string label = code_label(c.code, c.variant);
    property("version " + label, c.version.empty() ? "unknown" : c.version);
    if (!c.missing.empty()) property("missing " + label, c.missing);
  }
  return out + "</properties>\n";
}

}  // namespace

std::string escape_markup(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      out += kReplacement;
      ++i;
      continue;
    }
    if (length > 1) {
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += kReplacement;
        else out += c;
    }
    ++i;
  }
  return out;
}

std::string format_number(double value) { return std::isnan(value) ? "" : fmt::format("{:.6g}", value); }

void write_junit_xml(const std::vector<Row>& rows, const RunInfo& info, const std::string& path) {
  std::vector<std::string> tests;  // first-appearance order
  std::map<std::string, SuiteCounts> counts;
  std::map<std::string, std::string> cases;
  SuiteCounts total;
  for (const Row& r : rows) {
    if (!counts.count(r.test)) tests.push_back(r.test);
    count(counts[r.test], r.status);
    count(total, r.status);
    cases[r.test] += testcase(r);
  }
  const auto counted = [](const SuiteCounts& c) {
    return fmt::format(" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\"", c.tests, c.failures, c.errors,
                       c.skipped);
  };
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" + attribute("name", "demcheck") +
                    counted(total) + fmt::format(" time=\"{:.3f}\"", info.wall_seconds) + ">\n";
  const std::string props = properties(info);
  for (const std::string& test : tests) {
    out += "<testsuite" + attribute("name", "demcheck." + test) + counted(counts[test]) +
           attribute("timestamp", info.started_at) + attribute("hostname", info.host) + ">\n" + props +
           cases[test] + "</testsuite>\n";
  }
  out += "</testsuites>\n";
  write_file_atomically(path, out);
}

}  // namespace demcheck
