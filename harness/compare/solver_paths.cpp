#include "harness/compare/solver_paths.h"

#include <atomic>
#include <cmath>
#include <thread>

#include "harness/observe/observables.h"
#include "harness/report/results_io.h"
#include "harness/run/solver_runner.h"

namespace demcheck {

namespace {

bool many_body_can_run(const Case& c) {
  // the matrix's solver column already runs a bed in a container many-body
  return !c.container && many_body_path_holds(c);
}

// The same bits, or both NaN: pass; anything else fails.
Row path_row(const Case& c, const std::string& variant, const std::string& metric, double value, double expected) {
  Row row;
  row.test = c.test;
  row.case_label = c.label;
  row.model = to_string(c.model);
  row.code = "solver";
  row.variant = variant;
  row.metric = metric;
  row.value = value;
  row.expected = expected;
  row.reference = "solver";
  row.tol = 0.0;
  row.tol_kind = "abs";
  row.note = "the solver's two paths (System, ParticleSystem) run the same laws: the same bits on a two-body case";
  const bool same = value == expected || (std::isnan(value) && std::isnan(expected));
  if (same) {
    row.abs_err = row.rel_err = 0.0;
    row.status = "pass";
  } else {
    grade(row);
    row.status = "fail";
  }
  return row;
}

}  // namespace

std::vector<Row> solver_path_rows(const std::vector<Scenario>& scenarios,
                                  const std::vector<std::vector<CodeResults>>& matrix, bool many_body_solver,
                                  int threads) {
  struct Job {
    std::size_t scenario, index;
  };
  std::vector<Job> jobs;
  for (std::size_t si = 0; si < scenarios.size(); ++si)
    for (std::size_t k = 0; k < scenarios[si].cases.size(); ++k)
      if (many_body_can_run(scenarios[si].cases[k]) && matrix[si][0].results[k].run.status == "ok") jobs.push_back({si, k});
  std::vector<RunOutput> outputs(jobs.size());
  std::vector<Observables> observed(jobs.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      const Case& c = scenarios[jobs[j].scenario].cases[jobs[j].index];
      outputs[j] = run_solver(c, many_body_solver ? SolverPath::two_body : SolverPath::many_body);
      if (outputs[j].status == "ok") observed[j] = extract_observables(c, outputs[j].trajectory);
      outputs[j].trajectory = Trajectory{};
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  const std::string variant = many_body_solver ? "two-body" : "many-body";
  std::vector<Row> rows;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const Case& c = scenarios[jobs[j].scenario].cases[jobs[j].index];
    const Observables& matrix_path = matrix[jobs[j].scenario][0].results[jobs[j].index].observables;
    if (outputs[j].status != "ok") {
      Row row = path_row(c, variant, "run", std::nan(""), 0.0);
      row.status = "failed";
      row.note = outputs[j].log;
      rows.push_back(row);
      continue;
    }
    for (const auto& [metric, expected] : matrix_path.values) {
      const auto it = observed[j].values.find(metric);
      rows.push_back(path_row(c, variant, metric, it == observed[j].values.end() ? std::nan("") : it->second, expected));
    }
  }
  return rows;
}

}  // namespace demcheck
