#pragma once
// Exact Gauss-Newton influence u(x) = g^T (sum_i g_i g_i^T + delta I)^-1 g, g = dQ/dtheta, by the Gram
// trick (DESIGN.md): with a unit-upstream backprop over the reference columns (E_l = dQ/dz_l per sample,
// A_{l-1} the layer inputs), K = sum_l (E_l^T E_l) o (A_{l-1}^T A_{l-1} + 1). The P x P matrix and the
// per-sample gradients are never formed. delta = kappa * tr(K) / M scales the damping to the spectrum.
// Every product runs on the MLP's GEMM kernel (gemm.h): the reference signals are transposed once per
// build (E_l^T, A_{l-1}^T, M rows each) and reused by the query; the query's triangular solve is one
// product with L^-1.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

#include "agents/nn/mlp.h"

namespace usc {

class GramInfluence {
 public:
  // The M x M solve in float: delta = kappa tr(K)/M bounds cond(K + delta I) by 1 + M/kappa, and the
  // diagonal of the inverse then comes out to ~1e-6 relative (checked against double in the tests).
  using Scalar = float;
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  // Builds K from the first m columns of `ref` (a workspace after forward + unit-upstream backprop,
  // i.e. output_grad = 1 before Mlp::backprop) and factors K + delta I.
  void build(const Mlp& net, const MlpWork& ref, int m, double kappa);
  // Ridge leverage of the reference members: u_i = 1 - delta [(K + delta I)^-1]_ii, in [0, 1).
  void in_reference(Eigen::VectorXf& u);
  // Query form for the first q columns of another unit-upstream workspace:
  // u = (||g||^2 - k^T (K + delta I)^-1 k) / delta with k = G g. `ref` must be the workspace of the
  // last build (its transposed signals are reused).
  void query(const Mlp& net, const MlpWork& ref, const MlpWork& qw, int q, Eigen::VectorXf& u);

  double delta() const { return delta_; }
  double trace() const { return trace_; }
  const Mat& gram() const { return K_; }

 private:
  void invert_factor();   // inv_ = L^-1 (once per build)
  int m_ = 0;
  bool have_inv_ = false;
  double delta_ = 0.0, trace_ = 0.0;
  std::vector<Eigen::MatrixXf> et_, at_;   // per layer l: E_l^T (m x n_l), A_{l-1}^T (m x n_{l-1})
  Eigen::MatrixXf ee_, aa_, eq_, aq_;      // per-layer products: reference, query
  Mat K_, inv_, cross_, tmp_;
  Eigen::VectorXd gnorm_;
  Eigen::VectorXf en_, an_;
  Eigen::LLT<Mat> llt_;
};

}  // namespace usc
