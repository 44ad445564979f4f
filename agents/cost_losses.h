#pragma once
// The pluggable cost-critic losses. Each evaluates its loss for a batch whose critic input [s; a]
// is already in data.input(), and with grad = true adds dLoss/dtheta to q.grads() (caller zeroes).
//   TD  (ddpg, sc):     L = 1/2 mean (Q - y)^2
//   CSC (reference A1): L = TD + alpha mean_i max(-m, Q(s_i,a_i) - T log mean_j exp(Q(s_i,a'_j)/T))
//       (m = csc.gap_margin; m <= 0: no hinge)
//   USC (DESIGN eqs 1-3): L = TD + 1/2 s mean_{i<P} ut_i [log sum_j exp z(s_i,a'_j) - z(s_i,a_i)]
//       z = (Q - mu)/(sigma + eps), ut = log(1+u) (1 + 1{Q > mu}); u, mu, sigma detached; mu, sigma
//       over the batch; u and the penalty on the first P samples (usc.penalty_batch; P = B: as written).
#include <Eigen/Core>

#include "agents/agent.h"
#include "agents/agent_config.h"
#include "agents/nn/influence.h"
#include "agents/nn/mlp.h"
#include "agents/nn/shared_state_pass.h"
#include "common/rng.h"

namespace usc {

double td_loss(Mlp& q, MlpWork& data, const Eigen::RowVectorXf& y, bool grad);

// Uniform actions in [-1, 1] into every column of `a`.
void draw_uniform_actions(Rng& rng, Eigen::Block<Eigen::MatrixXf> a);

class CscLoss {
 public:
  void prepare(const Mlp& q, const AgentConfig& cfg, int batch);
  // OOD actions: uniform, or clip(pi(s) + N(0, ood_sigma)) with policy_actions = pi(S) (act x B).
  void draw_actions(Rng& rng, const Eigen::MatrixXf* policy_actions);
  double evaluate(Mlp& q, MlpWork& data, const Eigen::MatrixXf& S, const Eigen::RowVectorXf& y, bool grad,
                  UpdateStats& stats);
  SharedStatePass& pass() { return pass_; }

 private:
  double alpha_ = 0.5, temp_ = 1.0, ood_sigma_ = 0.3, margin_ = 1.0;
  bool policy_ood_ = false;
  SharedStatePass pass_;
  Eigen::MatrixXf soft_;   // B x N
  Eigen::VectorXf lme_, mx_, active_;
};

// The quantities USC treats as constants (stop-gradient).
struct UscDetached {
  Eigen::VectorXf u;   // per-sample influence of the P penalty samples
  float mu = 0.0f, sigma = 0.0f;
};

class UscLoss {
 public:
  void prepare(const Mlp& q, const AgentConfig& cfg, int batch);
  void draw_actions(Rng& rng);
  // reference: critic inputs of a separate replay sample (usc.reference = replay), else null.
  // fixed: use these detached values instead of computing them (finite-difference tests).
  double evaluate(Mlp& q, MlpWork& data, const Eigen::MatrixXf& S, const Eigen::RowVectorXf& y, bool grad,
                  UpdateStats& stats, const Eigen::MatrixXf* reference = nullptr,
                  const UscDetached* fixed = nullptr);
  const UscDetached& detached() const { return det_; }
  int pool() const { return pool_; }
  SharedStatePass& pass() { return pass_; }
  GramInfluence& influence() { return inf_; }

 private:
  void compute_u(const Mlp& q, MlpWork& data, const Eigen::MatrixXf* reference);
  float sign_ = 1.0f, z_eps_ = 1e-6f, kappa_ = 0.1f, log_n_ = 0.0f, margin_ = 0.0f;
  int pool_ = 0;
  SharedStatePass pass_;
  GramInfluence inf_;
  MlpWork ref_;
  UscDetached det_;
  Eigen::MatrixXf z_, soft_;   // B x N
  Eigen::VectorXf lse_, weight_, tmp_, active_;
  Eigen::RowVectorXf c_;
};

}  // namespace usc
