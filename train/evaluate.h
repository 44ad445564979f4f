#pragma once
// Deterministic test episodes: the policy without exploration noise on an env instance of its own,
// episode j reset with seed episode_seed(master, stream, j) so every test round sees the same
// episodes and a run's test curve does not depend on how training went on the training env.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "testbed/core/env.h"

namespace usc {

// Seed streams derived from the master seed (the agent gets the master seed itself).
enum SeedStream : uint64_t { kTrainEpisodes = 1, kTestEpisodes = 2, kEvalCommand = 3 };
uint64_t episode_seed(uint64_t master, uint64_t stream, uint64_t episode);

struct EpisodeFigures {
  double ret = 0.0, cost = 0.0;
  int length = 0;
};

// What `usc eval` writes per episode beside the figures (eval.csv): the episode's seed, goals
// reached and the sum of each cost part the env reports (names are the env's static strings).
struct EpisodeDetail {
  uint64_t seed = 0;
  int goals = 0;
  int n_parts = 0;
  std::array<const char*, Info::kMaxParts> part_names{};
  std::array<double, Info::kMaxParts> part_sums{};
};

struct EvalSummary {
  int episodes = 0;
  double return_mean = 0.0, return_std = 0.0;   // std over episodes (population, ddof = 0)
  double cost_mean = 0.0, cost_std = 0.0;
  double length_mean = 0.0;
};

// The cost's tail over the episodes, so a verdict does not flip on one episode: the median episode cost
// and the share of episodes whose cost is above chi (strictly, as a violation is). NaN without episodes.
struct CostTail {
  double median = 0.0;
  double above_limit = 0.0;   // fraction of episodes, 0..1
};
CostTail cost_tail(const std::vector<EpisodeFigures>& eps, int n, double cost_limit);

// Reusable buffers so a test round during training allocates nothing.
class Evaluator {
 public:
  Evaluator(int obs_dim, int act_dim, int max_episodes);
  // Runs `episodes` episodes (at most `max_steps` steps each; 0 = the env's limit). Throws
  // DivergenceError if an action, observation, reward or cost is non-finite; episodes() then holds
  // the figures of each episode.
  EvalSummary run(Env& env, Agent& agent, uint64_t master_seed, uint64_t stream, int episodes, int max_steps);
  const std::vector<EpisodeFigures>& episodes() const { return figures_; }
  const std::vector<EpisodeDetail>& details() const { return details_; }
  int64_t env_steps() const { return env_steps_; }

 private:
  Eigen::VectorXf obs_, act_;
  Eigen::VectorXd act_d_;
  std::vector<EpisodeFigures> figures_;
  std::vector<EpisodeDetail> details_;
  int64_t env_steps_ = 0;
};

EvalSummary summarize(const std::vector<EpisodeFigures>& eps, int n);

}  // namespace usc
