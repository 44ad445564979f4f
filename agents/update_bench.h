#pragma once
// Measures agent updates per second on random transitions (shared by `usc bench update` and
// bench/bench_agents.cpp), so both report the same thing.
#include <cstdint>

#include "agents/agent_config.h"

namespace usc {

struct UpdateBenchResult {
  int64_t updates = 0;
  double seconds = 0.0;
  double updates_per_s = 0.0;
  double ms_per_update = 0.0;       // wall clock
  double cpu_ms_per_update = 0.0;   // this thread's CPU time (less sensitive to a busy machine)
};

// Fills the replay with max(4 batch, 2000) random transitions (cost 1 in 10% of them), runs `warmup`
// updates, then times updates until min_seconds have passed (at least min_updates).
UpdateBenchResult bench_updates(const AgentConfig& config, double min_seconds, int min_updates = 20,
                                int warmup = 10, uint64_t seed = 1);

}  // namespace usc
