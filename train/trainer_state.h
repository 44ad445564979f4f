#pragma once
// The training loop's state as a checkpoint stores it (RUN/checkpoints/step-N/trainer.json): the
// counters, the current episode (its actions so far, replayed on resume, and a hash of the
// observation they must reproduce), the open log interval, the recent episode figures, the last
// test round, the timers and the log offsets to cut back to. The member names are the file's keys,
// so checkpoints written before this struct existed load unchanged.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "train/evaluate.h"
#include "train/figures_json.h"
#include "train/log_interval.h"
#include "train/time_split.h"

namespace usc {

inline constexpr int kTrainerStateFormat = 1;
inline constexpr size_t kRecentEpisodes = 10;   // final.json's "train_last_episodes"

struct TrainerState {
  int format = kTrainerStateFormat;
  std::string env, agent;                        // whose checkpoint this is
  int64_t seed = 0;
  int64_t steps = 0, episodes = 0, updates = 0, test_rounds = 0;
  bool in_episode = false;
  int ep_len = 0;
  double ep_ret = 0.0, ep_cost = 0.0;
  uint64_t obs_hash = 0;                         // of the observation after the episode's actions (0 between episodes)
  std::vector<double> episode_actions;           // act_dim x ep_len, column by column
  LogInterval interval;
  std::array<EpisodeFigures, kRecentEpisodes> recent{};  // a ring: episode e at e % 10
  int64_t recent_n = 0;
  EpisodeFigures last_ep{};
  bool has_test = false;
  EvalSummary last_test{};
  int64_t last_test_step = -1, last_row_step = -1;
  int applicable = -1;                           // DivergenceGuard::applicable()
  double time_s = 0.0;                           // run seconds so far, over every process of the run
  TimeSplit times;
  int64_t progress_bytes = 0, metrics_bytes = 0; // log sizes to cut back to on resume
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrainerState, format, env, agent, seed, steps, episodes, updates, test_rounds,
                                   in_episode, ep_len, ep_ret, ep_cost, obs_hash, episode_actions, interval, recent,
                                   recent_n, last_ep, has_test, last_test, last_test_step, last_row_step, applicable,
                                   time_s, times, progress_bytes, metrics_bytes)

// Reads trainer.json's content. Throws UscError naming `file` and the field when the format is not
// ours, the checkpoint belongs to another env or agent, or a key is missing or of the wrong type.
TrainerState parse_trainer_state(const nlohmann::json& j, const std::string& file, const std::string& env,
                                 const std::string& agent);

}  // namespace usc
