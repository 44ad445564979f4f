#include "agents/nn/mlp.h"

#include <cmath>

#include "agents/nn/gemm.h"
#include "common/error.h"

namespace usc {

Mlp::Mlp(std::vector<int> sizes, Head head) : sizes_(std::move(sizes)), head_(head) {
  if (sizes_.size() < 2) throw UscError("mlp: needs at least an input and an output size");
  for (int s : sizes_)
    if (s <= 0) throw UscError("mlp: layer sizes must be positive");
  w_off_.assign(sizes_.size(), 0);
  b_off_.assign(sizes_.size(), 0);
  int off = 0;
  for (int l = 1; l <= layers(); ++l) {
    w_off_[l] = off;
    off += sizes_[l] * sizes_[l - 1];
    b_off_[l] = off;
    off += sizes_[l];
  }
  params_ = Eigen::VectorXf::Zero(off);
  grads_ = Eigen::VectorXf::Zero(off);
}

void Mlp::init(Rng& rng, float head_scale) {
  for (int l = 1; l <= layers(); ++l) {
    const float bound = l == layers() ? head_scale : 1.0f / std::sqrt(static_cast<float>(sizes_[l - 1]));
    auto w = W(l);
    for (int j = 0; j < w.cols(); ++j)
      for (int i = 0; i < w.rows(); ++i) w(i, j) = static_cast<float>(rng.uniform(-bound, bound));
    auto bb = b(l);
    for (int i = 0; i < bb.size(); ++i) bb(i) = static_cast<float>(rng.uniform(-bound, bound));
  }
}

void Mlp::prepare(MlpWork& w, int cols) const {
  const size_t n = sizes_.size();
  if (w.a.size() != n) {
    w.a.assign(n, Eigen::MatrixXf());
    w.delta.assign(n, Eigen::MatrixXf());
    w.wt.assign(n, Eigen::MatrixXf());
  }
  for (size_t l = 0; l < n; ++l) {
    if (w.a[l].rows() != sizes_[l] || w.a[l].cols() != cols) w.a[l].setZero(sizes_[l], cols);
    if (w.delta[l].rows() != sizes_[l] || w.delta[l].cols() != cols) w.delta[l].setZero(sizes_[l], cols);
    if (l > 0 && (w.wt[l].rows() != sizes_[l - 1] || w.wt[l].cols() != sizes_[l]))
      w.wt[l].setZero(sizes_[l - 1], sizes_[l]);
  }
  w.cols = cols;
}

// z_l = W_l a_{l-1} + b_l, with the ReLU of hidden layers fused into the product.
void Mlp::layer_forward(MlpWork& w, int l) const {
  const auto& in = w.a[l - 1];
  auto& z = w.a[l];
  GemmExtras x;
  x.bias = b(l).data();
  gemm(l < layers() ? Epilogue::BiasRelu : Epilogue::Bias, sizes_[l], w.cols, sizes_[l - 1], W(l).data(),
       sizes_[l], in.data(), 1, in.rows(), z.data(), z.rows(), x);
  if (l == layers() && head_ == Head::Tanh) z = z.array().tanh().matrix();
}

void Mlp::forward(MlpWork& w) const {
  for (int l = 1; l <= layers(); ++l) layer_forward(w, l);
}

void Mlp::forward_from_z1(MlpWork& w) const {
  // Layer 1's activation, which forward() fuses into the product.
  if (layers() > 1) w.a[1] = w.a[1].cwiseMax(0.0f);
  else if (head_ == Head::Tanh) w.a[1] = w.a[1].array().tanh().matrix();
  for (int l = 2; l <= layers(); ++l) layer_forward(w, l);
}

void Mlp::backprop(MlpWork& w, bool input_grad) const {
  const int L = layers();
  if (head_ == Head::Tanh) w.delta[L].array() *= (1.0f - w.a[L].array().square());
  for (int l = L; l >= 1; --l) {
    if (l == 1 && !input_grad) break;
    // delta_{l-1} = W_l^T delta_l, masked by the ReLU of layer l-1. W_l^T's columns are W_l's rows: a
    // one-row W_l is already that column, wider ones are transposed into scratch first.
    const int m = sizes_[l - 1], k = sizes_[l];
    const float* wt = W(l).data();
    if (k > 1) {
      transpose_into(k, m, W(l).data(), k, w.wt[l].data(), m);
      wt = w.wt[l].data();
    }
    GemmExtras x;
    x.mask = w.a[l - 1].data();
    x.ld_mask = m;
    gemm(l > 1 ? Epilogue::MaskPositive : Epilogue::Store, m, w.cols, k, wt, m, w.delta[l].data(), 1, k,
         w.delta[l - 1].data(), m, x);
  }
}

void Mlp::accumulate_grads(const MlpWork& w, int first_layer) {
  for (int l = std::max(1, first_layer); l <= layers(); ++l) {
    // gW_l += delta_l a_{l-1}^T: B(sample, unit) = a_{l-1}(unit, sample).
    gemm(Epilogue::Add, sizes_[l], sizes_[l - 1], w.cols, w.delta[l].data(), sizes_[l], w.a[l - 1].data(),
         sizes_[l - 1], 1, gW(l).data(), sizes_[l]);
    gb(l).noalias() += w.delta[l].rowwise().sum();
  }
}

void Mlp::backward(MlpWork& w, bool input_grad) {
  backprop(w, input_grad);
  accumulate_grads(w);
}

void Mlp::unit_upstream(MlpWork& w) const {
  forward(w);
  w.output_grad().setOnes();
  backprop(w, false);
}

void Mlp::scale_deltas(MlpWork& w, const Eigen::Ref<const Eigen::RowVectorXf>& c) {
  for (size_t l = 1; l < w.delta.size(); ++l) w.delta[l].array().rowwise() *= c.array();
}

void polyak(Mlp& target, const Mlp& source, float tau) {
  target.params() = (1.0f - tau) * target.params() + tau * source.params();
}

float clip_grad_norm(Mlp& net, float max_norm) {
  const float n = net.grads().norm();
  if (max_norm > 0.0f && n > max_norm) net.grads() *= max_norm / n;
  return n;
}

}  // namespace usc
