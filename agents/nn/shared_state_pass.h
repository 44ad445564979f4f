#pragma once
// A critic Q([s; a]) evaluated at N actions per state, column j*B + i = (s_i, a_ij). The state part of
// the first layer, W_s s_i + b_1, is computed once per state and shared by its N actions, in the
// forward pass and in the weight gradient (sum of the N deltas times s_i^T). CSC's OOD term and USC's
// random-action logsumexp both use it.
#include <Eigen/Core>

#include "agents/nn/mlp.h"

namespace usc {

class SharedStatePass {
 public:
  void prepare(const Mlp& q, int obs_dim, int batch, int n_actions);
  // Actions of the pass: act_dim x (N*B) block of the workspace input, column j*B + i.
  Eigen::Block<Eigen::MatrixXf> actions() { return work_.a[0].bottomRows(act_dim_); }
  // Q at every (state, action) pair into output() (1 x N*B). S: obs_dim x B.
  void forward(const Mlp& q, const ConstMatRef& S);
  const Eigen::MatrixXf& output() const { return work_.output(); }
  // Set dLoss/dQ per column here before backward.
  Eigen::MatrixXf& output_grad() { return work_.output_grad(); }
  // Accumulates dLoss/dtheta into q.grads() (forward must have run with the same S).
  void backward(Mlp& q, const ConstMatRef& S);
  int batch() const { return batch_; }
  int n_actions() const { return n_; }

 private:
  int obs_dim_ = 0, act_dim_ = 0, batch_ = 0, n_ = 0;
  MlpWork work_;
  Eigen::MatrixXf ps_, dsum_;
};

}  // namespace usc
