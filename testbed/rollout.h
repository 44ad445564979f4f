#pragma once
// Scripted rollouts: the engine behind `usc rollout` and the determinism tests.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "testbed/core/env.h"

namespace usc {

enum class RolloutPolicy { Random, Zero, Forward };

struct RolloutOptions {
  uint64_t seed = 0;
  int steps = 1000;                          // total env steps (episodes restart when one ends)
  RolloutPolicy policy = RolloutPolicy::Random;
  std::vector<Eigen::VectorXd> actions;      // replayed when non-empty (then cycled by policy after the end)
  std::string trace_csv;                     // one row per step when non-empty (car envs: pose and speeds)
};

struct RolloutSummary {
  double total_return = 0.0;
  double total_cost = 0.0;
  int steps = 0;
  int episodes = 0;
  int goals = 0;
  std::string hash;                          // FNV-1a over every observation, reward, cost and flag
};

RolloutSummary run_rollout(Env& env, const RolloutOptions& opt);
// Reads a CSV of actions (one row per step, comma separated, optional header); UscError with file:line.
std::vector<Eigen::VectorXd> read_actions_csv(const std::string& path, int act_dim);

}  // namespace usc
