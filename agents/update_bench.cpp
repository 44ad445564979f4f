#include "agents/update_bench.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "common/rng.h"

namespace usc {

UpdateBenchResult bench_updates(const AgentConfig& config, double min_seconds, int min_updates, int warmup,
                                uint64_t seed) {
  AgentConfig cfg = config;
  const int fill = std::max(4 * cfg.batch, 2000);
  cfg.replay_capacity = std::max(cfg.replay_capacity, fill);
  auto agent = make_agent(cfg, seed);
  Rng rng(seed, 7);
  std::vector<float> o(cfg.obs_dim), o2(cfg.obs_dim), a(cfg.act_dim);
  for (int t = 0; t < fill; ++t) {
    for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
    for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
    agent->random_action(a.data());
    agent->store(o.data(), a.data(), static_cast<float>(rng.uniform()), rng.uniform() < 0.1 ? 1.0f : 0.0f,
                 o2.data(), rng.uniform() < 0.01);
  }
  agent->end_episode(2.0 * cfg.cost_limit + 1.0);   // lambda > 0, as in a constrained run
  for (int i = 0; i < warmup; ++i) agent->update();
  using clock = std::chrono::steady_clock;
  auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  UpdateBenchResult r;
  const double c0 = cpu_now();
  const auto t0 = clock::now();
  double elapsed = 0.0;
  do {
    agent->update();
    ++r.updates;
    elapsed = std::chrono::duration<double>(clock::now() - t0).count();
  } while (elapsed < min_seconds || r.updates < min_updates);
  r.cpu_ms_per_update = 1e3 * (cpu_now() - c0) / static_cast<double>(r.updates);
  r.seconds = elapsed;
  r.updates_per_s = r.updates / elapsed;
  r.ms_per_update = 1e3 * elapsed / r.updates;
  return r;
}

}  // namespace usc
