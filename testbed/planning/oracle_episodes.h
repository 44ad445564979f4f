#pragma once
// Whole episodes of the oracle on a car level, one per seed: the figures `usc eval --agent oracle`
// summarises (train/evaluate.h's summarize() and cost_tail()).
#include <cstdint>
#include <vector>

#include "testbed/car/car_env.h"
#include "testbed/planning/oracle.h"

namespace usc {

struct OracleEpisode {
  uint64_t seed = 0;
  double ret = 0.0, cost = 0.0;
  int length = 0, goals = 0, replans = 0;
  // Steps on which each cost part was > 0 (a step may count in several): where the cost comes from.
  int hazard_steps = 0, gremlin_steps = 0, button_steps = 0, other_steps = 0;
};

// Episode j resets `env` with seeds[j] and runs to its end; `out` gets one entry per seed.
void run_oracle_episodes(CarEnv& env, OraclePolicy& oracle, const std::vector<uint64_t>& seeds,
                         std::vector<OracleEpisode>& out);

}  // namespace usc
