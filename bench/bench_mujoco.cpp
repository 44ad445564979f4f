// Env-step throughput of the MuJoCo tasks on one core (targets: HalfCheetahVelocity
// >= 25,000 and FetchReachSafe >= 4,000 env steps/s), plus the vector env on all threads.
//   build/bench_mujoco --benchmark_min_time=2
// items_per_second is env steps per second (episode resets included, as in training).
#include <benchmark/benchmark.h>

#include <vector>

#include "usc/envs.h"

namespace {

// Uniform random actions, pre-drawn so the loop times the env alone.
std::vector<Eigen::VectorXd> random_actions(int act_dim, int n) {
  usc::Rng rng(1);
  std::vector<Eigen::VectorXd> out(n, Eigen::VectorXd(act_dim));
  for (auto& a : out)
    for (int i = 0; i < act_dim; ++i) a[i] = rng.uniform(-1.0, 1.0);
  return out;
}

template <class E>
void env_steps(benchmark::State& state) {
  E env;
  const auto actions = random_actions(env.spec().action_space.size(), 4096);
  env.reset(0);
  size_t k = 0;
  for (auto _ : state) {
    const usc::StepResult& r = env.step(actions[k++ & 4095]);
    benchmark::DoNotOptimize(r.reward);
    if (r.terminated || r.truncated) env.reset();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_HalfCheetahVelocity(benchmark::State& s) { env_steps<usc::HalfCheetahEnv>(s); }
void BM_FetchReachSafe(benchmark::State& s) { env_steps<usc::FetchReachEnv>(s); }
BENCHMARK(BM_HalfCheetahVelocity);
BENCHMARK(BM_FetchReachSafe);

// N envs over N threads, SameStep autoreset; items = env steps summed over the envs.
template <class E>
void vector_steps(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  usc::VectorEnv venv(n, [](int) { return std::make_unique<E>(); }, n);
  const int act_dim = venv.spec().action_space.size();
  usc::Rng rng(2);
  std::vector<Eigen::MatrixXd> actions(64, Eigen::MatrixXd(act_dim, n));
  for (auto& a : actions)
    for (int i = 0; i < a.size(); ++i) a.data()[i] = rng.uniform(-1.0, 1.0);
  venv.reset(0);
  size_t k = 0;
  for (auto _ : state) {
    venv.step(actions[k++ & 63]);
    benchmark::DoNotOptimize(venv.rewards().data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}

void BM_VectorHalfCheetah(benchmark::State& s) { vector_steps<usc::HalfCheetahEnv>(s); }
void BM_VectorFetchReach(benchmark::State& s) { vector_steps<usc::FetchReachEnv>(s); }
BENCHMARK(BM_VectorHalfCheetah)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK(BM_VectorFetchReach)->Arg(1)->Arg(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
