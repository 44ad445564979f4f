#include "agents/nn/shared_state_pass.h"

#include "agents/nn/gemm.h"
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
  const int h = q.sizes()[1], in = q.in_dim(), cols = batch_ * n_;
  const float* W1 = q.W(1).data();
  GemmExtras x;
  x.bias = q.b(1).data();
  // ps = W_s S + b_1 once per state; z_1 = W_a a for every column, then each block of B adds ps.
  gemm(Epilogue::Bias, h, batch_, obs_dim_, W1, h, S.data(), 1, S.outerStride(), ps_.data(), h, x);
  gemm(Epilogue::Store, h, cols, act_dim_, W1 + static_cast<long>(obs_dim_) * h, h, work_.a[0].data() + obs_dim_, 1,
       in, work_.a[1].data(), h);
  for (int j = 0; j < n_; ++j) work_.a[1].middleCols(j * batch_, batch_) += ps_;
  q.forward_from_z1(work_);
}

void SharedStatePass::backward(Mlp& q, const ConstMatRef& S) {
  q.backprop(work_, false);
  q.accumulate_grads(work_, 2);
  const auto& d1 = work_.delta[1];
  dsum_ = d1.leftCols(batch_);
  for (int j = 1; j < n_; ++j) dsum_ += d1.middleCols(j * batch_, batch_);
  const int h = q.sizes()[1], in = q.in_dim(), cols = batch_ * n_;
  float* gW1 = q.gW(1).data();
  // gW_s += dsum S^T and gW_a += d_1 A^T (B(sample, unit) read from the transposed side).
  gemm(Epilogue::Add, h, obs_dim_, batch_, dsum_.data(), h, S.data(), S.outerStride(), 1, gW1, h);
  gemm(Epilogue::Add, h, act_dim_, cols, d1.data(), h, work_.a[0].data() + obs_dim_, in, 1,
       gW1 + static_cast<long>(obs_dim_) * h, h);
  q.gb(1).noalias() += dsum_.rowwise().sum();
}

}  // namespace usc
