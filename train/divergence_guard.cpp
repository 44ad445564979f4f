#include "train/divergence_guard.h"

#include <cmath>

#include "train/finite.h"

namespace usc {
namespace {
constexpr int kAlwaysApplicable = (1 << 0) | (1 << 2) | (1 << kLambdaStat);  // reward critic, actor, lambda
}  // namespace

DivergenceGuard::DivergenceGuard(int obs_dim, int act_dim) {
  probe_obs_.setZero(obs_dim, 1);
  probe_act_.setZero(act_dim, 1);
  probe_out_.setZero(1);
}

int DivergenceGuard::first_bad_stat(const UpdateStatValues& v) {
  if (applicable_ < 0) {
    applicable_ = kAlwaysApplicable;
    for (size_t i = 0; i < v.size(); ++i) if (std::isfinite(v[i])) applicable_ |= 1 << i;
  }
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) && (std::isinf(v[i]) || (applicable_ >> i & 1))) return static_cast<int>(i);
  return -1;
}

std::string DivergenceGuard::bad_stat_text(int field, double value, int64_t update) {
  return std::string("non-finite ") + (field == kLambdaStat ? "lambda" : "loss/statistic") + " " +
         kUpdateStatNames[static_cast<size_t>(field)] + " (" + (std::isnan(value) ? "nan" : "inf") + ") in update " +
         std::to_string(update);
}

const char* DivergenceGuard::probe_parameters(Agent& agent, const Eigen::VectorXf& obs, const Eigen::VectorXf& act) {
  probe_obs_.col(0) = obs;
  agent.policy_actions(probe_obs_, probe_act_);
  if (!all_finite(probe_act_)) return "the actor's output";
  probe_act_.col(0) = act;
  agent.cost_values(probe_obs_, probe_act_, probe_out_);
  if (!all_finite(probe_out_)) return "the cost critic's output";
  agent.reward_values(probe_obs_, probe_act_, probe_out_);
  if (!all_finite(probe_out_)) return "the reward critic's output";
  return nullptr;
}

}  // namespace usc
