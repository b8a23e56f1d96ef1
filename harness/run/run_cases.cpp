#include <atomic>
#include <thread>

#include "harness/run/run_cases.h"

namespace demcheck {

int default_threads() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

void run_parallel(const std::vector<std::function<void()>>& jobs, int threads) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < jobs.size(); k = next++) jobs[k]();
  };
  std::vector<std::thread> pool;
  const int count = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  for (int k = 0; k < count; ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

std::vector<CaseResult> run_cases(const std::vector<Case>& cases, int threads, bool keep_trajectories) {
  std::vector<CaseResult> results(cases.size());
  std::vector<std::function<void()>> jobs;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    jobs.push_back([&, k] {
      CaseResult& r = results[k];
      r.source = &cases[k];
      r.run = run_solver(cases[k]);
      if (r.run.status == "ok") r.observables = extract_observables(cases[k], r.run.trajectory);
      if (!keep_trajectories) r.run.trajectory = Trajectory{};
    });
  }
  run_parallel(jobs, threads);
  return results;
}

}  // namespace demcheck
