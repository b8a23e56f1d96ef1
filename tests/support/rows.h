// Divergence-table rows for tests: make_row(test, case, metric, value) and the fields a test
// cares about set by name, e.g.
//   Row r = make_row("rolling", "v0=1", "distance", 2.5484).code("lammps").tol(1e-3).status("pass");
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include "demcheck/core/results.h"

namespace demcheck::test {

class RowBuilder {
 public:
  // Model "hertz", code "solver", reference "analytic", expected = value; the errors, the tolerance
  // and the status keep Row's defaults until set.
  RowBuilder(std::string test, std::string case_label, std::string metric, double value) {
    row_.test = std::move(test);
    row_.case_label = std::move(case_label);
    row_.model = "hertz";
    row_.code = "solver";
    row_.metric = std::move(metric);
    row_.value = value;
    row_.expected = value;
    row_.reference = "analytic";
  }

  RowBuilder& code(std::string code) {
    row_.code = std::move(code);
    return *this;
  }
  RowBuilder& expected(double expected) {
    row_.expected = expected;
    return *this;
  }
  // abs_err = value - expected and rel_err = abs_err / |expected|, as grading computes them.
  RowBuilder& errors() {
    row_.abs_err = row_.value - row_.expected;
    row_.rel_err = row_.abs_err / std::abs(row_.expected);
    return *this;
  }
  // The tolerance; its kind "abs" when it is finite, "" (not asserted) when it is NaN.
  RowBuilder& tol(double tol) { return this->tol(tol, std::isfinite(tol) ? "abs" : ""); }
  RowBuilder& tol(double tol, std::string kind) {
    row_.tol = tol;
    row_.tol_kind = std::move(kind);
    return *this;
  }
  RowBuilder& status(std::string status) {
    row_.status = std::move(status);
    return *this;
  }

  const Row& row() const { return row_; }
  operator Row() const { return row_; }  // NOLINT: a builder stands where a Row is expected

 private:
  Row row_;
};

inline RowBuilder make_row(std::string test, std::string case_label, std::string metric, double value) {
  return RowBuilder(std::move(test), std::move(case_label), std::move(metric), value);
}

}  // namespace demcheck::test
