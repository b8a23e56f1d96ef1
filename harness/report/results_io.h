// The divergence table on disk: grading a row, results.json (the contract with users' scripts)
// and the markdown summary. Every file is written atomically (PATH.tmp, then rename).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "demcheck/core/results.h"

namespace demcheck {

// Fills abs_err, rel_err and status from value, expected, tol and tol_kind:
// - abs_err = value - expected (signed); rel_err = abs_err / |expected| (signed; 0 when both are 0,
//   NaN when expected is 0 and value is not);
// - status "info" when tol is NaN (not asserted), else "pass" if |abs_err| <= tol (tol_kind "abs")
//   or |rel_err| <= tol (tol_kind "rel"), "fail" otherwise, also when value or expected is NaN;
// - rows already "unavailable" or "failed" are left alone.
// Throws std::invalid_argument for a finite tol with a tol_kind other than "abs" or "rel".
void grade(Row& row);

// One row as a JSON object with keys test, case, model, code, metric, value, expected, reference,
// abs_err, rel_err, tol, tol_kind, status, note, variant. Non-finite numbers are written as null.
nlohmann::json to_json(const Row& row);
// The inverse; null or a missing number reads as NaN, a missing string as "".
Row row_from_json(const nlohmann::json& j);

// A JSON array, one object per row, numbers with full (round-trip) precision.
void write_results_json(const std::vector<Row>& rows, const std::string& path);
std::vector<Row> read_results_json(const std::string& path);

// Markdown: header_text, a summary of counts by status per test, then one section per test (in
// first-appearance order) with a table case | model | code | metric | value | expected | abs_err |
// rel_err | tol | status | note. Numbers with 6 significant digits.
void write_results_md(const std::vector<Row>& rows, const std::string& path,
                      const std::string& header_text);

}  // namespace demcheck
