// optimal on the lab run (lab_run.h): every goal by each cost, with the slowest goal's
// seconds as a counter, since the claim of docs/retrieval.md is for each goal. The merge
// is outside the timing.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "foon/search/search.h"
#include "lab_run.h"

namespace {

const std::string lab_videos = std::string(FOON_DATA_DIR) + "/foon-lab/foon_api-FOON-111";

void BM_LabRunOptimal(benchmark::State& state, foon::search::Cost cost) {
  if (!std::filesystem::is_directory(lab_videos)) {
    state.SkipWithError("the FOON data folder is missing");
    return;
  }
  static const foon::bench::LabRun run = foon::bench::lab_run(lab_videos);
  static const foon::search::Problem problem(run.foon, run.kitchen, {}, {});
  foon::search::Options options;
  options.cost = cost;
  options.time_limit = 10;
  double slowest = 0;
  std::size_t trees = 0, proved = 0;
  for (auto _ : state) {
    trees = proved = 0;
    for (const auto goal : run.goals) {
      const auto start = std::chrono::steady_clock::now();
      const auto result = foon::search::find_task_tree(problem, goal, foon::search::Method::optimal, options);
      slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      trees += result.outcome == foon::search::SearchResult::Outcome::found;
      proved += result.proved && result.outcome == foon::search::SearchResult::Outcome::found;
    }
  }
  state.counters["goals"] = static_cast<double>(run.goals.size());
  state.counters["trees"] = static_cast<double>(trees);
  state.counters["proved"] = static_cast<double>(proved);
  state.counters["slowest_goal_s"] = slowest;
}
BENCHMARK_CAPTURE(BM_LabRunOptimal, steps, foon::search::Cost::steps)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_LabRunOptimal, success, foon::search::Cost::success)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
