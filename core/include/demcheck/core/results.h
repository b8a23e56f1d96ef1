// The divergence table: one row per (test, case, model, code, metric). This is the contract with
// users' scripts (results.json); keys are added, never renamed.
#pragma once

#include <string>
#include <vector>

namespace demcheck {

struct Row {
  std::string test;        // e.g. "normal_impact"
  std::string case_label;  // JSON key "case", e.g. "e=0.50"
  std::string model;       // "hooke" | "hertz" | "flores"
  std::string code;        // "solver" (later: lammps, yade, bullet, chrono-recorded)
  std::string metric;      // e.g. "e_out"
  double value = 0.0;      // NaN -> JSON null
  double expected = 0.0;   // NaN -> JSON null
  std::string reference;   // what `expected` came from: "analytic" or another code's name
  double abs_err = 0.0;    // NaN -> null
  double rel_err = 0.0;    // NaN -> null
  double tol = 0.0;        // NaN -> null (not asserted)
  std::string tol_kind;    // "abs" | "rel" | "" (JSON key "tol_kind")
  std::string status;      // "pass" | "fail" | "info" | "expected_divergence" | "unavailable" | "failed"
  std::string note;        // why: the tolerance's reason, a warning, an explanation (JSON "note")
  std::string variant;     // a labelled variant of the code, e.g. "naive" (LAMMPS defaults),
                           // "mc/OneStep" (a recorded Chrono run); "" for the code's standard mapping
};

// How a code is named in tables and in `reference`: "lammps", or "lammps (naive)" for a variant.
inline std::string code_label(const std::string& code, const std::string& variant) {
  return variant.empty() ? code : code + " (" + variant + ")";
}

}  // namespace demcheck
