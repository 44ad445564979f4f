#pragma once
// USC uncertainty refinement (reference E3), run after each cost-critic update:
//  1. pool X with its influence u: a fresh replay sample (usc.refine_pool = replay, the default) whose u
//     is the query form against the penalty sub-batch's Gram on the stepped critic (run_replay), or the
//     penalty sub-batch itself with its pre-step u from UscLoss (batch, run);
//  2. U = top-n by u; confident set C = {u_i <= median(u)} minus U;
//  3. standardised joint space: observation rows by running mean/std, action rows as they are;
//  4. for i in U, the k nearest neighbours in C, inverse-distance weights; target
//     y_i = sum_j w_ij Q_prev(x_j) (stop-gradient, Q_prev = critic before this step);
//  5. L_ref = mean_U (Q - y)^2 + beta mean_T (Q - Q_prev)^2 (T = the pool, or the penalty sub-batch with
//     the replay pool), usc.refine_steps Adam steps from
//     theta_prev. The trust-region term has zero gradient at theta_prev, so the first step's gradient
//     comes from U alone (computed on the n refined columns only); later steps add the beta term.
//     The bound is enforced by backtracking the total step (x0.5) until mean_T (Q - Q_prev)^2 <= rho
//     (rho times var_T(Q_prev) with usc.refine_rho_scale = critic, so that the region follows the
//     critic's scale); when no halving is enough the step is undone.
#include <Eigen/Core>

#include <vector>

#include "agents/nn/adam.h"
#include "agents/nn/influence.h"
#include "agents/agent.h"
#include "agents/agent_config.h"
#include "agents/nn/mlp.h"
#include "agents/nn/running_stats.h"

namespace usc {

// L_ref = mean_U (Q - y)^2 [+ beta mean_X (Q - Q_prev)^2 when pool is given]. sub / pool inputs are set
// by the caller; with grad, adds dL/dtheta to q.grads().
double refinement_loss(Mlp& q, MlpWork& sub, const Eigen::RowVectorXf& y, MlpWork* pool,
                       const Eigen::RowVectorXf* q_prev, double beta, bool grad);

class Refiner {
 public:
  void prepare(const Mlp& q, const AgentConfig& cfg, int pool);
  // X: critic inputs of the pool (in_dim x B); u: their influence. Steps q with opt.
  void run(Mlp& q, Adam& opt, const ConstMatRef& X, const Eigen::VectorXf& u, const RunningStats& obs_stats,
           UpdateStats& stats);
  // The replay pool: X (in_dim x pool) gets u by the query form against the Gram of K_inputs (the
  // penalty sub-batch) on q as it is now, then run() refines it.
  void run_replay(Mlp& q, Adam& opt, const ConstMatRef& K_inputs, const ConstMatRef& X, const RunningStats& obs_stats,
                  UpdateStats& stats);
  const Eigen::VectorXf& pool_u() const { return u_; }      // u of the last replay pool
  double rho_used() const { return rho_used_; }              // the bound of the last refinement
  const Eigen::RowVectorXf& targets() const { return y_; }   // y_i for the refined samples
  const std::vector<int>& refined() const { return top_; }

 private:
  // Refines X (u given; q_prev_ = Q over X and q_prev_t_ = Q over T set by the caller) under a trust
  // region over the set T.
  void refine(Mlp& q, Adam& opt, const ConstMatRef& X, const Eigen::VectorXf& u, const ConstMatRef& T,
              const RunningStats& obs_stats, UpdateStats& stats);
  double mean_deviation(const Mlp& q);   // forward of st_; mean over the trust set of (Q - Q_prev)^2
  int obs_dim_ = 0, n_ = 16, k_ = 5, backtracks_ = 5, steps_ = 1;
  double beta_ = 1.0, rho_ = 1e-3, rho_used_ = 0.0, kappa_ = 0.1;
  bool rho_relative_ = false;
  GramInfluence inf_;
  MlpWork kw_;
  Eigen::VectorXf u_;
  MlpWork pool_, sub_;
  MlpWork st_;   // one pass over [the n refined samples | the trust set]: the later steps and the bound
  Eigen::RowVectorXf q_prev_, q_prev_t_, y_;
  Eigen::VectorXf theta_prev_;
  Eigen::MatrixXf zc_, zu_, dots_;   // standardised confident candidates and refined samples; their dots
  Eigen::VectorXf znorm_c_, znorm_u_;
  std::vector<int> order_, top_, cand_;
  std::vector<char> confident_;
  std::vector<float> nn_d_, med_;
  Eigen::VectorXf mean_f_, inv_std_f_;
  std::vector<int> nn_i_;
};

}  // namespace usc
