#pragma once
// The one actor-critic core behind all five agents: deterministic tanh actor, reward critic Q_R, cost
// critic Q_C, Polyak targets, replay, exploration noise, Lagrange multiplier. The algorithms differ
// only in the cost-critic loss (td / CSC / USC), USC's refinement step, the actor's use of Q_C (not in
// ddpg) and CSC's execution-time filter.
#include <memory>
#include <vector>

#include "agents/nn/adam.h"
#include "agents/agent.h"
#include "agents/agent_config.h"
#include "agents/cost_losses.h"
#include "agents/cost_normalizer.h"
#include "agents/lagrange.h"
#include "agents/nn/mlp.h"
#include "agents/noise.h"
#include "agents/refinement.h"
#include "agents/rejection_filter.h"
#include "agents/replay_buffer.h"
#include "agents/nn/running_stats.h"
#include "common/rng.h"

namespace usc {

class ActorCriticAgent final : public Agent {
 public:
  ActorCriticAgent(const AgentConfig& config, uint64_t seed);

  Algo algo() const override { return cfg_.algo; }
  int obs_dim() const override { return cfg_.obs_dim; }
  int act_dim() const override { return cfg_.act_dim; }
  void act(const float* obs, bool explore, float* action) override;
  void random_action(float* action) override;
  void store(const float* obs, const float* action, float reward, float cost, const float* next_obs,
             bool terminal) override;
  int replay_size() const override { return replay_.size(); }
  UpdateStats update() override;
  void end_episode(double episode_cost) override {
    if (!lambda_reads_tests()) lagrange_.end_episode(episode_cost);
  }
  void end_test_episode(double episode_cost) override {
    if (lambda_reads_tests()) lagrange_.end_episode(episode_cost);
  }
  void begin_episode() override { noise_.reset(); }
  double lambda() const override { return uses_lambda() ? lagrange_.lambda() : 0.0; }
  int64_t filter_activations() const override { return activations_; }
  int64_t filter_fallbacks() const override { return fallbacks_; }
  void cost_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) override;
  void reward_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) override;
  void policy_actions(const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) override;
  void save(const std::string& path, bool with_replay) const override;
  void load(const std::string& path) override;
  uint64_t parameter_hash() const override;

  // Introspection for tests and benchmarks.
  const AgentConfig& config() const { return cfg_; }
  Mlp& actor() { return actor_; }
  Mlp& reward_critic() { return qr_; }
  Mlp& cost_critic() { return qc_; }
  Mlp& reward_critic2_target() { return qr2_targ_; }   // agent.twin_reward_critic only
  Lagrange& lagrange() { return lagrange_; }
  const ReplayBuffer& replay() const { return replay_; }
  int64_t updates() const { return updates_; }
  // The CSC rejection threshold now.
  double csc_epsilon() const;

 private:
  bool uses_lambda() const { return cfg_.algo != Algo::DDPG; }
  // The policy at s' in the critics' targets: the target actor, or the current one (OmniSafe's DDPG).
  const Mlp& next_policy() const { return cfg_.target_policy == "current" ? actor_ : actor_targ_; }
  bool lambda_reads_tests() const { return cfg_.lambda_signal == "test"; }
  void critic_input(MlpWork& w, const Eigen::MatrixXf& S, const Eigen::MatrixXf& A);
  // agent.obs_normalize: (s - mean) / std clipped, in place, with the running statistics of now.
  void refresh_obs_scale();
  void normalise_obs(Eigen::Ref<Eigen::MatrixXf> obs) const;
  // A replay sample (with replacement, idx.size() of them) as critic inputs [obs; act], obs normalised.
  void sample_critic_inputs(std::vector<int>& idx, Batch& batch, Eigen::MatrixXf& inputs);
  // agent.cost_nstep > 1: targ_w_ and actor_targ_w_ set up at the end state of each sample's cost run.
  void prepare_cost_runs();
  void evaluate_critic(const Mlp& q, const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out);

  AgentConfig cfg_;
  Rng rng_;
  Mlp actor_, actor_targ_, qr_, qr_targ_, qc_, qc_targ_;
  Adam actor_opt_, qr_opt_, qc_opt_, refine_opt_;
  Mlp qr2_, qr2_targ_;   // agent.twin_reward_critic: the second reward critic and its target
  Adam qr2_opt_;
  ReplayBuffer replay_;
  ActionNoise noise_;
  Lagrange lagrange_;
  RunningStats obs_stats_;
  CostNormalizer cost_norm_;                  // agent.cost_normalize: the replay's cost scale
  RunningStats unit_stats_;                   // n = 0: mean 0, std 1 (refinement's space when obs are normalised)
  Eigen::VectorXf obs_mean_, obs_inv_std_;    // refresh_obs_scale(): obs_stats_ in float
  float obs_clip_ = 10.0f;
  int64_t updates_ = 0, activations_ = 0, fallbacks_ = 0;

  // Update workspaces (sized once in the constructor).
  Batch batch_, ref_batch_, refine_batch_;   // refine_batch_: refinement's replay pool
  MlpWork actor_w_, actor_targ_w_, qr_w_, qc_w_, targ_w_, pi_q_w_;
  Eigen::RowVectorXf y_r_, y_c_, qr_next_;   // qr_next_: min of the two target reward critics (twin)
  Eigen::RowVectorXf run_cost_, run_discount_;   // agent.cost_nstep > 1: each sample's paid cost and bootstrap weight
  Eigen::MatrixXf run_next_obs_;                 //   and the state its bootstrap reads
  Eigen::MatrixXf ref_inputs_, refine_inputs_;
  std::vector<int> ref_idx_, refine_idx_;
  CscLoss csc_;
  UscLoss usc_;
  Refiner refiner_;
  // act() workspaces.
  MlpWork act_w_;
  RejectionFilter filter_;
  Eigen::VectorXf pi_, first_;
};

}  // namespace usc
