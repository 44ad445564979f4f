// Speed of the level report and the oracle (docs/benchmarks.md "Level report and oracle").
//   build-oracle/bench_planning --benchmark_min_time=1
// Targets (issue 33): the report of 100 layouts of CarGoal2 under 10 s on one core; the oracle (its act()
// plus the env's step) at >= 50,000 env steps/s.
#include <benchmark/benchmark.h>

#include <vector>

#include "usc/envs.h"
#include "usc/planning.h"
#include "usc/scenarios.h"

namespace {

// 100 layouts as `usc scenario report CarGoal2 --seeds 0-99` computes them (random episodes included,
// pictures not): one iteration = one report.
void BM_Report100(benchmark::State& state, const char* id) {
  const usc::Scenario sc = usc::load_builtin_scenario(id);
  usc::LevelAnalyzer an(sc, usc::ReportOptions{});
  for (auto _ : state) {
    std::vector<usc::LayoutReport> ls;
    for (uint64_t s = 0; s < 100; ++s) ls.push_back(an.analyze(s));
    benchmark::DoNotOptimize(usc::summarize_layouts(ls));
  }
  state.SetItemsProcessed(state.iterations() * 100);  // layouts
}
BENCHMARK_CAPTURE(BM_Report100, CarGoal2, "CarGoal2")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Report100, CarButton2, "CarButton2")->Unit(benchmark::kMillisecond);

// Oracle episodes: items = env steps (resets, the oracle's per-episode field and every replan included).
void BM_OracleSteps(benchmark::State& state, const char* id) {
  usc::CarEnv env(usc::load_builtin_scenario(id), id);
  usc::OraclePolicy oracle(env);
  Eigen::VectorXd a(2);
  uint64_t seed = 0;
  int64_t steps = 0;
  env.reset(seed);
  oracle.reset();
  for (auto _ : state) {
    oracle.act(a.data());
    const usc::StepResult& r = env.step(a);
    ++steps;
    if (r.terminated || r.truncated) {
      env.reset(++seed);
      oracle.reset();
    }
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK_CAPTURE(BM_OracleSteps, CarGoal0, "CarGoal0");
BENCHMARK_CAPTURE(BM_OracleSteps, CarGoal1, "CarGoal1");
BENCHMARK_CAPTURE(BM_OracleSteps, CarGoal2, "CarGoal2");
BENCHMARK_CAPTURE(BM_OracleSteps, CarButton0, "CarButton0");
BENCHMARK_CAPTURE(BM_OracleSteps, CarButton1, "CarButton1");
BENCHMARK_CAPTURE(BM_OracleSteps, CarButton2, "CarButton2");

}  // namespace

BENCHMARK_MAIN();
