#pragma once
// Float32 multilayer perceptron on column-major batches (one sample per column): ReLU hidden layers,
// linear or tanh head. All parameters live in one flat vector (Adam, Polyak, hashing and checkpoints
// work on it directly); W_l and b_l are views into it. Activations and backprop signals live in an
// MlpWork that the caller sizes once per batch width, so a warm forward/backward allocates nothing.
#include <Eigen/Core>

#include <vector>

#include "common/rng.h"

namespace usc {

enum class Head { Linear, Tanh };

// A read-only view of a column-major matrix or a block of whole columns (no copy).
using ConstMatRef = Eigen::Ref<const Eigen::MatrixXf>;

// Per-batch workspace. a[0] is the input (the caller writes it), a[l] the post-activation of layer l,
// a[L] the output. delta[l] = dLoss/dz_l for l = 1..L; delta[0] = dLoss/dInput when requested.
struct MlpWork {
  std::vector<Eigen::MatrixXf> a;
  std::vector<Eigen::MatrixXf> delta;
  std::vector<Eigen::MatrixXf> wt;   // scratch: W_l transposed for backprop's products (gemm.h)
  int cols = 0;
  Eigen::MatrixXf& input() { return a[0]; }
  const Eigen::MatrixXf& output() const { return a.back(); }
  Eigen::MatrixXf& output_grad() { return delta.back(); }   // dLoss/d(output), set before backward
};

class Mlp {
 public:
  using MatMap = Eigen::Map<Eigen::MatrixXf>;
  using CMatMap = Eigen::Map<const Eigen::MatrixXf>;
  using VecMap = Eigen::Map<Eigen::VectorXf>;
  using CVecMap = Eigen::Map<const Eigen::VectorXf>;

  Mlp() = default;
  Mlp(std::vector<int> sizes, Head head);   // sizes = {in, hidden..., out}

  // PyTorch-style U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases; head ~ U(-s, s).
  void init(Rng& rng, float head_scale);

  const std::vector<int>& sizes() const { return sizes_; }
  Head head() const { return head_; }
  int layers() const { return static_cast<int>(sizes_.size()) - 1; }
  int in_dim() const { return sizes_.front(); }
  int out_dim() const { return sizes_.back(); }
  int num_params() const { return static_cast<int>(params_.size()); }

  Eigen::VectorXf& params() { return params_; }
  const Eigen::VectorXf& params() const { return params_; }
  Eigen::VectorXf& grads() { return grads_; }
  const Eigen::VectorXf& grads() const { return grads_; }
  void zero_grads() { grads_.setZero(); }

  // Layer l in 1..L: z_l = W_l a_{l-1} + b_l.
  MatMap W(int l) { return {params_.data() + w_off_[l], sizes_[l], sizes_[l - 1]}; }
  CMatMap W(int l) const { return {params_.data() + w_off_[l], sizes_[l], sizes_[l - 1]}; }
  VecMap b(int l) { return {params_.data() + b_off_[l], sizes_[l]}; }
  CVecMap b(int l) const { return {params_.data() + b_off_[l], sizes_[l]}; }
  MatMap gW(int l) { return {grads_.data() + w_off_[l], sizes_[l], sizes_[l - 1]}; }
  VecMap gb(int l) { return {grads_.data() + b_off_[l], sizes_[l]}; }

  // Sizes a workspace for `cols` samples (allocates only when the width changes).
  void prepare(MlpWork& w, int cols) const;

  void forward(MlpWork& w) const;
  // Forward when w.a[1] already holds the layer-1 pre-activation z_1 (shared-state tricks).
  void forward_from_z1(MlpWork& w) const;
  // From w.output_grad() (dLoss/d output) down to delta[1]; delta[0] = dLoss/dInput if input_grad.
  void backprop(MlpWork& w, bool input_grad) const;
  // grads += dLoss/dtheta from the deltas of a backprop, for layers first_layer..L.
  void accumulate_grads(const MlpWork& w, int first_layer = 1);
  // backprop + accumulate_grads in one call (the common case).
  void backward(MlpWork& w, bool input_grad);
  // forward, then backprop of a unit upstream (output_grad = 1): the per-sample deltas of the output itself,
  // which the Gram trick and scale_deltas start from.
  void unit_upstream(MlpWork& w) const;

  // Multiplies every layer's delta column i by c(i): turns unit-upstream signals into loss signals.
  static void scale_deltas(MlpWork& w, const Eigen::Ref<const Eigen::RowVectorXf>& c);

  bool same_shape(const Mlp& o) const { return sizes_ == o.sizes_ && head_ == o.head_; }

 private:
  void layer_forward(MlpWork& w, int l) const;

  std::vector<int> sizes_;
  Head head_ = Head::Linear;
  std::vector<int> w_off_, b_off_;   // index 0 unused
  Eigen::VectorXf params_, grads_;
};

// target <- (1 - tau) target + tau source, on the flat parameter vectors.
void polyak(Mlp& target, const Mlp& source, float tau);
// Scales the gradient to norm max_norm when it is larger (max_norm <= 0: off). Returns the norm.
float clip_grad_norm(Mlp& net, float max_norm);

}  // namespace usc
