// Google Benchmark of one agent update (obs 72, act 2, batch 256, one core) for every agent and the
// two reference sizes, plus the pieces USC adds (Gram influence, random-action pass).
#include <benchmark/benchmark.h>

#include <vector>

#include "usc/agents.h"
#include "usc/envs.h"
#include "usc/kernels.h"

namespace {

std::unique_ptr<usc::ActorCriticAgent> filled_agent(usc::Algo algo, int hidden) {
  usc::AgentConfig cfg;
  cfg.algo = algo;
  cfg.actor_hidden = cfg.critic_hidden = {hidden, hidden};
  cfg.replay_capacity = 4096;
  auto agent = std::make_unique<usc::ActorCriticAgent>(cfg, 1);
  usc::Rng rng(2);
  std::vector<float> o(72), o2(72), a(2);
  for (int t = 0; t < 2048; ++t) {
    for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
    for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
    agent->random_action(a.data());
    agent->store(o.data(), a.data(), 0.5f, rng.uniform() < 0.1 ? 1.0f : 0.0f, o2.data(), false);
  }
  agent->end_episode(100.0);   // lambda > 0
  for (int i = 0; i < 5; ++i) agent->update();
  return agent;
}

void BM_Update(benchmark::State& state) {
  const auto algo = static_cast<usc::Algo>(state.range(0));
  const int hidden = static_cast<int>(state.range(1));
  auto agent = filled_agent(algo, hidden);
  for (auto _ : state) benchmark::DoNotOptimize(agent->update());
  state.SetLabel(std::string(usc::to_string(algo)) + " " + std::to_string(hidden) + "x" + std::to_string(hidden));
}
BENCHMARK(BM_Update)
    ->ArgsProduct({{static_cast<int>(usc::Algo::DDPG), static_cast<int>(usc::Algo::SC), static_cast<int>(usc::Algo::CSC),
                    static_cast<int>(usc::Algo::USC_NR), static_cast<int>(usc::Algo::USC)},
                   {64, 256}})
    ->Unit(benchmark::kMillisecond);

// agent.cost_nstep: the sc update at 64x64 with the replay holding chained 1000-step episodes (each step's obs
// the last step's next_obs, as the trainer stores them), so the cost runs are n steps long; n = 1 is the one-step
// target. The extra cost is the runs' loop plus a second target forward at the runs' end states.
void BM_UpdateCostNstep(benchmark::State& state) {
  usc::AgentConfig cfg;
  cfg.algo = usc::Algo::SC;
  cfg.cost_nstep = static_cast<int>(state.range(0));
  cfg.replay_capacity = 20000;
  auto agent = std::make_unique<usc::ActorCriticAgent>(cfg, 1);
  usc::Rng rng(2);
  std::vector<float> o(72), o2(72), a(2);
  for (int t = 0; t < 20000; ++t) {
    if (t % 1000 == 0) for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
    for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
    agent->random_action(a.data());
    agent->store(o.data(), a.data(), 0.5f, rng.uniform() < 0.1 ? 1.0f : 0.0f, o2.data(), false);
    o = o2;
  }
  agent->end_episode(100.0);
  for (int i = 0; i < 5; ++i) agent->update();
  for (auto _ : state) benchmark::DoNotOptimize(agent->update());
  state.SetLabel("sc 64x64, cost_nstep " + std::to_string(cfg.cost_nstep));
}
BENCHMARK(BM_UpdateCostNstep)->Arg(1)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_GramInfluence(benchmark::State& state) {
  const int hidden = static_cast<int>(state.range(0)), M = static_cast<int>(state.range(1));
  usc::Rng rng(3);
  usc::Mlp net({74, hidden, hidden, 1}, usc::Head::Linear);
  net.init(rng, 3e-3f);
  usc::MlpWork w;
  net.prepare(w, M);
  for (int j = 0; j < M; ++j)
    for (int i = 0; i < 74; ++i) w.input()(i, j) = static_cast<float>(rng.uniform(-1, 1));
  net.forward(w);
  w.output_grad().setOnes();
  net.backprop(w, false);
  usc::GramInfluence inf;
  Eigen::VectorXf u;
  for (auto _ : state) {
    inf.build(net, w, M, 0.1);
    inf.in_reference(u);
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_GramInfluence)->ArgsProduct({{64, 256}, {128, 256}})->Unit(benchmark::kMicrosecond);

// Calibration: raw Eigen float GEMM (h x h) * (h x 256), the unit the update is made of. Compare its
// GFLOP/s with DESIGN.md's 140 GFLOP/s anchor to tell a slow update from a busy machine.
void BM_Gemm(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  Eigen::MatrixXf W = Eigen::MatrixXf::Random(h, h), A = Eigen::MatrixXf::Random(h, 256), Z(h, 256);
  for (auto _ : state) {
    Z.noalias() = W * A;
    benchmark::DoNotOptimize(Z.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * h * h * 256, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Gemm)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// The same product through agents/gemm.h (what the MLP runs): a side-by-side ratio with BM_Gemm.
void BM_GemmFused(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  Eigen::MatrixXf W = Eigen::MatrixXf::Random(h, h), A = Eigen::MatrixXf::Random(h, 256), Z(h, 256);
  for (auto _ : state) {
    usc::gemm(usc::Epilogue::Store, h, 256, h, W.data(), h, A.data(), 1, h, Z.data(), h);
    benchmark::DoNotOptimize(Z.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * h * h * 256, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(usc::gemm_uses_avx512() ? "avx512 kernel" : "eigen");
}
BENCHMARK(BM_GemmFused)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// One hidden layer's forward as the MLP did it before gemm.h (GEMM, bias pass, ReLU pass) and as it
// does now (one fused call).
void BM_LayerForwardEigen(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  Eigen::MatrixXf W = Eigen::MatrixXf::Random(h, h), A = Eigen::MatrixXf::Random(h, 256), Z(h, 256);
  Eigen::VectorXf b = Eigen::VectorXf::Random(h);
  for (auto _ : state) {
    Z.noalias() = W * A;
    Z.colwise() += b;
    Z = Z.cwiseMax(0.0f);
    benchmark::DoNotOptimize(Z.data());
  }
}
BENCHMARK(BM_LayerForwardEigen)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

void BM_LayerForwardFused(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  Eigen::MatrixXf W = Eigen::MatrixXf::Random(h, h), A = Eigen::MatrixXf::Random(h, 256), Z(h, 256);
  Eigen::VectorXf b = Eigen::VectorXf::Random(h);
  usc::GemmExtras x;
  x.bias = b.data();
  for (auto _ : state) {
    usc::gemm(usc::Epilogue::BiasRelu, h, 256, h, W.data(), h, A.data(), 1, h, Z.data(), h, x);
    benchmark::DoNotOptimize(Z.data());
  }
}
BENCHMARK(BM_LayerForwardFused)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
