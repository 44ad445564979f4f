#include "agents/shared_state_pass.h"

#include "common/error.h"

namespace usc {

void SharedStatePass::prepare(const Mlp& q, int obs_dim, int batch, int n_actions) {
  if (obs_dim <= 0 || obs_dim >= q.in_dim()) throw UscError("shared-state pass: bad observation size");
  obs_dim_ = obs_dim;
  act_dim_ = q.in_dim() - obs_dim;
  batch_ = batch;
  n_ = n_actions;
  q.prepare(work_, batch * n_actions);
  if (ps_.rows() != q.sizes()[1] || ps_.cols() != batch) {
    ps_.setZero(q.sizes()[1], batch);
    dsum_.setZero(q.sizes()[1], batch);
  }
}

void SharedStatePass::forward(const Mlp& q, const ConstMatRef& S) {
  const auto W1 = q.W(1);
  ps_.noalias() = W1.leftCols(obs_dim_) * S;
  ps_.colwise() += q.b(1);
  work_.a[1].noalias() = W1.rightCols(act_dim_) * work_.a[0].bottomRows(act_dim_);
  for (int j = 0; j < n_; ++j) work_.a[1].middleCols(j * batch_, batch_) += ps_;
  q.forward_from_z1(work_);
}

void SharedStatePass::backward(Mlp& q, const ConstMatRef& S) {
  q.backprop(work_, false);
  q.accumulate_grads(work_, 2);
  const auto& d1 = work_.delta[1];
  dsum_ = d1.leftCols(batch_);
  for (int j = 1; j < n_; ++j) dsum_ += d1.middleCols(j * batch_, batch_);
  auto gW1 = q.gW(1);
  gW1.leftCols(obs_dim_).noalias() += dsum_ * S.transpose();
  gW1.rightCols(act_dim_).noalias() += d1 * work_.a[0].bottomRows(act_dim_).transpose();
  q.gb(1).noalias() += dsum_.rowwise().sum();
}

}  // namespace usc
