// The matrix of scenarios x codes, run on a pool of workers.
#include "harness/run/matrix.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "harness/run/code_registry.h"
#include "harness/kinds/kinds.h"
#include "harness/observe/observables_util.h"

namespace demcheck {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string code_label(const CodeResults& c) { return demcheck::code_label(c.code, c.variant); }

// The observables of a finished run; the trajectory stays only where asked (all: `demcheck run`).
void finish_case(CaseResult& r, const Scenario& s, const Case& c, bool keep_all_trajectories = false) {
  r.source = &c;
  if (r.run.status == "ok") r.observables = extract_observables(c, r.run.trajectory);
  if (!keep_all_trajectories && !kinds::keeps_trajectory(s, c)) r.run.trajectory = Trajectory{};
}


// The models of a scenario's cases, in their first order: one group (process) each.
std::vector<NormalModel> models_of(const Scenario& s) {
  std::vector<NormalModel> models;
  for (const Case& c : s.cases)
    if (std::find(models.begin(), models.end(), c.model) == models.end()) models.push_back(c.model);
  return models;
}

// One group through a reference code. An adapter that throws or returns a wrong number of cases
// gives `failed` rows naming the work folder, never an aborted run.
// A case that uses a feature the code has not declared (its allow-list, capabilities.h) is
// unavailable with the reason and never reaches the adapter.
std::vector<RunOutput> run_group_checked(const ReferenceCode& code, const std::vector<Case>& group,
                                         const ReferenceContext& context) {
  std::vector<RunOutput> outputs(group.size());
  std::vector<Case> declared;
  std::vector<std::size_t> declared_index;
  for (std::size_t k = 0; k < group.size(); ++k) {
    const std::string reason = undeclared_features(demcheck::code_label(code.name, code.variant), code.capabilities, group[k]);
    if (reason.empty()) {
      declared.push_back(group[k]);
      declared_index.push_back(k);
    } else {
      outputs[k].status = "unavailable";
      outputs[k].log = reason;
    }
  }
  if (declared.empty()) return outputs;
  std::vector<RunOutput> ran;
  std::string failure;
  try {
    ran = code.run_group(declared, context);
    if (ran.size() != declared.size()) failure = "the adapter returned a wrong number of cases";
  } catch (const std::exception& e) {
    failure = std::string("the adapter threw: ") + e.what();
  }
  if (!failure.empty()) {
    ran.assign(declared.size(), RunOutput{});
    for (RunOutput& o : ran) {
      o.status = "failed";
      o.log = failure + "; work folder: " + context.work_dir;
    }
  }
  for (std::size_t k = 0; k < declared.size(); ++k) outputs[declared_index[k]] = std::move(ran[k]);
  return outputs;
}

}  // namespace

CodeResults run_reference(const Scenario& s, const ReferenceCode& code, const ReferenceContext& context) {
  CodeResults out;
  out.code = code.name;
  out.variant = code.variant;
  out.description = code.description;
  out.results.resize(s.cases.size());
  for (NormalModel model : models_of(s)) {
    std::vector<std::size_t> indices;
    std::vector<Case> group;
    for (std::size_t k = 0; k < s.cases.size(); ++k)
      if (s.cases[k].model == model) {
        indices.push_back(k);
        group.push_back(s.cases[k]);
      }
    ReferenceContext c = context;
    c.work_dir = (std::filesystem::absolute(context.work_dir) / to_string(model)).string();
    std::filesystem::create_directories(c.work_dir);
    const auto start = std::chrono::steady_clock::now();
    std::vector<RunOutput> outputs = run_group_checked(code, group, c);
    out.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t n = 0; n < indices.size(); ++n) {
      out.results[indices[n]].run = std::move(outputs[n]);
      finish_case(out.results[indices[n]], s, s.cases[indices[n]], true);
    }
  }
  return out;
}

// The solver's cost per case and step (two to six bodies), measured; scheduling only.
constexpr double kSolverCaseStepSeconds = 1e-6;

double case_steps(const Case& c) { return (c.settle_time + c.duration) / c.dt; }

std::vector<std::vector<CodeResults>> run_matrix(const std::vector<Scenario>& scenarios, const MatrixOptions& options) {
  std::vector<ReferenceCode> references;
  if (!options.solver_only)
    for (ReferenceCode& code : reference_codes())
      if (options.codes.empty() ||
          std::find(options.codes.begin(), options.codes.end(), code.name) != options.codes.end())
        references.push_back(std::move(code));
  std::vector<std::vector<CodeResults>> matrix(scenarios.size());
  std::vector<std::function<void()>> jobs;
  std::vector<double> costs;  // estimated seconds per job, for the order only
  std::mutex time_lock;
  // Groups whose input another variant of the same code already runs (ReferenceCode::input_key).
  struct CopiedGroup {
    std::size_t scenario, from, to;  // matrix columns
    std::vector<std::size_t> indices;
  };
  std::vector<CopiedGroup> copies;
  std::map<std::string, std::size_t> column_of_input;  // scenario, code, cases and key -> column
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    const Scenario& s = scenarios[si];
    matrix[si].resize(1 + references.size());
    CodeResults& solver = matrix[si][0];
    solver.code = "solver";
    solver.description = "demcheck's own solver";
    solver.results.resize(s.cases.size());
    for (std::size_t k = 0; k < s.cases.size(); ++k) {
      // a step costs per body: a bed of 255 bodies is not a two-body step
      const double bodies = static_cast<double>(s.cases[k].bodies.size());
      const double cost = case_steps(s.cases[k]) * kSolverCaseStepSeconds * std::max(1.0, bodies / 2.0);
      costs.push_back(cost);
      if (options.progress) options.progress->expect("solver", 1, cost);
      jobs.push_back([&, si, k, cost] {
        const Case& c = scenarios[si].cases[k];
        CaseResult& r = matrix[si][0].results[k];
        const auto start = std::chrono::steady_clock::now();
        r.run = options.many_body_solver && many_body_path_holds(c) ? run_solver(c, SolverPath::many_body) : run_solver(c);
        r.run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        finish_case(r, scenarios[si], c);
        if (options.progress) options.progress->done("solver", 1, cost);
        std::lock_guard<std::mutex> lock(time_lock);
        matrix[si][0].wall_seconds += r.run.wall_seconds;
      });
    }
    for (std::size_t ri = 0; ri < references.size(); ++ri) {
      CodeResults& code = matrix[si][1 + ri];
      code.code = references[ri].name;
      code.variant = references[ri].variant;
      code.description = references[ri].description;
      code.results.resize(s.cases.size());
      code.missing = references[ri].missing ? references[ri].missing() : std::string();
      if (!code.missing.empty()) {
        for (std::size_t k = 0; k < s.cases.size(); ++k) {
          code.results[k].source = &s.cases[k];
          code.results[k].run.status = "unavailable";
          code.results[k].run.log = "not installed: " + code.missing;
        }
        continue;
      }
      if (si == 0 && references[ri].version) code.version = references[ri].version();
      // One group per model: the cases of a sweep, in one process.
      std::vector<NormalModel> models = models_of(s);
      const bool whole = references[ri].one_group_per_scenario;
      if (whole) models.resize(1);
      for (NormalModel model : models) {
        // The group: the cases of this model (of every model for one_group_per_scenario).
        std::vector<std::size_t> indices;
        double steps = 0.0;
        for (std::size_t k = 0; k < s.cases.size(); ++k)
          if (whole || s.cases[k].model == model) {
            indices.push_back(k);
            steps += case_steps(s.cases[k]);
          }
        if (references[ri].input_key) {
          std::vector<Case> group;
          for (std::size_t k : indices) group.push_back(s.cases[k]);
          std::string key;
          try {
            key = references[ri].input_key(group);
          } catch (const std::exception&) {
            key.clear();  // cannot tell: run it
          }
          if (!key.empty()) {
            std::string full = fmt::format("{}\n{}\n", si, references[ri].name);
            for (std::size_t k : indices) full += fmt::format("{} ", k);
            full += "\n" + key;
            const auto [found, inserted] = column_of_input.emplace(std::move(full), 1 + ri);
            if (!inserted) {
              copies.push_back({si, found->second, 1 + ri, indices});
              continue;
            }
          }
        }
        const double cost = references[ri].start_seconds + steps * references[ri].case_step_seconds;
        const std::string label = demcheck::code_label(references[ri].name, references[ri].variant);
        costs.push_back(cost);
        if (options.progress) options.progress->expect(label, indices.size(), cost);
        jobs.push_back([&, si, ri, model, whole, cost, indices, label] {
          const Scenario& sc = scenarios[si];
          std::vector<Case> group;
          for (std::size_t k : indices) group.push_back(sc.cases[k]);
          CodeResults& cr = matrix[si][1 + ri];
          ReferenceContext context;
          context.timeout_seconds = options.timeout_seconds;
          context.work_dir = (std::filesystem::absolute(options.work_dir) /
                              (cr.variant.empty() ? cr.code : cr.code + "-" + cr.variant) / sc.test /
                              std::filesystem::path(sc.source_file).stem() / (whole ? "all" : to_string(model)))
                                 .string();
          std::filesystem::create_directories(context.work_dir);
          const auto start = std::chrono::steady_clock::now();
          std::vector<RunOutput> outputs = run_group_checked(references[ri], group, context);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          for (std::size_t n = 0; n < indices.size(); ++n) {
            cr.results[indices[n]].run = std::move(outputs[n]);
            finish_case(cr.results[indices[n]], sc, sc.cases[indices[n]]);
          }
          if (options.progress) options.progress->done(label, indices.size(), cost);
          std::lock_guard<std::mutex> lock(time_lock);
          cr.wall_seconds += seconds;
        });
      }
    }
  }
  if (costs.size() != jobs.size()) throw std::logic_error("run_matrix: one cost per job");
  // Longest first, so that the last job to finish is a short one (a stable order: ties keep theirs).
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<std::function<void()>> ordered;
  for (std::size_t k : order) ordered.push_back(std::move(jobs[k]));
  run_parallel(ordered, options.threads);
  for (const CopiedGroup& copy : copies) {
    const CodeResults& from = matrix[copy.scenario][copy.from];
    CodeResults& to = matrix[copy.scenario][copy.to];
    for (std::size_t k : copy.indices) {
      to.results[k] = from.results[k];
      to.results[k].run.wall_seconds = 0.0;
      if (to.results[k].run.status == "unavailable") continue;
      to.results[k].run.log = fmt::format("{} ran this input, identical line for line (the deck apart from its "
                                          "header), so it ran once; its output: {}",
                                          code_label(from), from.results[k].run.log);
      to.results[k].run.warnings.push_back(fmt::format("the same input as {}, line for line: run once, its output", code_label(from)));
    }
  }
  return matrix;
}

}  // namespace demcheck
