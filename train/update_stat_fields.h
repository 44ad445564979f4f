#pragma once
// The fields of an agent's UpdateStats in one fixed order. The learner's keys in metrics.jsonl, the
// interval sums in trainer.json (stat_sum, stat_n) and the divergence guard's mask of fields that
// must stay finite (bit i = field i) all follow it. New fields go at the end (old checkpoints' shorter
// arrays then still load: train/log_interval.h).
#include <array>

#include "agents/agent.h"

namespace usc {

inline constexpr int kUpdateStatCount = 12;
using UpdateStatValues = std::array<double, kUpdateStatCount>;

inline constexpr std::array<const char*, kUpdateStatCount> kUpdateStatNames = {
    "reward_critic_loss", "cost_critic_loss", "actor_loss",       "lambda", "mean_q_cost",
    "mean_u",             "penalty_term",     "refine_deviation", "refined",
    "refine_gap_before",  "refine_gap_after", "refine_halvings"};
inline constexpr int kLambdaStat = 3;   // metrics.jsonl reports the agent's current lambda instead
inline constexpr int kRefinedStat = 8;  // a count: summed over a log interval, not averaged

inline UpdateStatValues update_stat_values(const UpdateStats& s) {
  return {s.reward_critic_loss, s.cost_critic_loss, s.actor_loss, s.lambda, s.mean_q_cost,
          s.mean_u, s.penalty_term, s.refine_deviation, static_cast<double>(s.refined),
          s.refine_gap_before, s.refine_gap_after, s.refine_halvings};
}

}  // namespace usc
