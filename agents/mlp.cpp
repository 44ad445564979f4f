#include "agents/mlp.h"

#include <cmath>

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
  if (w.a.size() != n) { w.a.assign(n, Eigen::MatrixXf()); w.delta.assign(n, Eigen::MatrixXf()); }
  for (size_t l = 0; l < n; ++l) {
    if (w.a[l].rows() != sizes_[l] || w.a[l].cols() != cols) w.a[l].setZero(sizes_[l], cols);
    if (w.delta[l].rows() != sizes_[l] || w.delta[l].cols() != cols) w.delta[l].setZero(sizes_[l], cols);
  }
  w.cols = cols;
}

void Mlp::forward(MlpWork& w) const {
  w.a[1].noalias() = W(1) * w.a[0];
  w.a[1].colwise() += b(1);
  forward_from_z1(w);
}

void Mlp::forward_from_z1(MlpWork& w) const {
  const int L = layers();
  for (int l = 1; l <= L; ++l) {
    auto& z = w.a[l];
    if (l > 1) {
      z.noalias() = W(l) * w.a[l - 1];
      z.colwise() += b(l);
    }
    if (l < L) z = z.cwiseMax(0.0f);
    else if (head_ == Head::Tanh) z = z.array().tanh().matrix();
  }
}

void Mlp::backprop(MlpWork& w, bool input_grad) const {
  const int L = layers();
  if (head_ == Head::Tanh) w.delta[L].array() *= (1.0f - w.a[L].array().square());
  for (int l = L; l >= 1; --l) {
    if (l == 1 && !input_grad) break;
    w.delta[l - 1].noalias() = W(l).transpose() * w.delta[l];
    if (l > 1) w.delta[l - 1] = (w.a[l - 1].array() > 0.0f).select(w.delta[l - 1], 0.0f);
  }
}

void Mlp::accumulate_grads(const MlpWork& w, int first_layer) {
  for (int l = std::max(1, first_layer); l <= layers(); ++l) {
    gW(l).noalias() += w.delta[l] * w.a[l - 1].transpose();
    gb(l).noalias() += w.delta[l].rowwise().sum();
  }
}

void Mlp::backward(MlpWork& w, bool input_grad) {
  backprop(w, input_grad);
  accumulate_grads(w);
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
