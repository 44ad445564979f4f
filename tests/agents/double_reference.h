#pragma once
// Independent double-precision references for the science tests: an MLP forward and per-sample
// gradient written from the formulas (not through Mlp::forward/backprop or the GEMM kernels), and the
// Gauss-Newton influence from explicit per-sample gradients G (M x P) with a double M x M solve.
// Only the float parameters are shared with the code under test.
#include <Eigen/Dense>

#include <cmath>
#include <vector>

#include "agents/nn/mlp.h"
#include "common/rng.h"

namespace usc::ref {

// The network's parameters in double, and its forward / per-sample gradient from the formulas:
// z_l = W_l a_{l-1} + b_l, a_l = relu(z_l) for hidden layers, output z_L or tanh(z_L).
struct DoubleMlp {
  std::vector<Eigen::MatrixXd> W;   // index 0 unused
  std::vector<Eigen::VectorXd> b;
  bool tanh_head = false;

  explicit DoubleMlp(const Mlp& net) : W(net.layers() + 1), b(net.layers() + 1), tanh_head(net.head() == Head::Tanh) {
    for (int l = 1; l <= net.layers(); ++l) {
      W[l] = net.W(l).cast<double>();
      b[l] = net.b(l).cast<double>();
    }
  }
  int layers() const { return static_cast<int>(W.size()) - 1; }
  int num_params() const {
    int p = 0;
    for (int l = 1; l <= layers(); ++l) p += static_cast<int>(W[l].size() + b[l].size());
    return p;
  }

  // Pre-activations of every layer for one input (z[0] = x).
  std::vector<Eigen::VectorXd> pre(const Eigen::VectorXd& x) const {
    std::vector<Eigen::VectorXd> z(layers() + 1);
    z[0] = x;
    Eigen::VectorXd a = x;
    for (int l = 1; l <= layers(); ++l) {
      z[l] = W[l] * a + b[l];
      a = l < layers() ? Eigen::VectorXd(z[l].cwiseMax(0.0)) : z[l];
    }
    return z;
  }
  double output(const Eigen::VectorXd& x) const {
    const double zL = pre(x).back()(0);
    return tanh_head ? std::tanh(zL) : zL;
  }
  // Smallest |pre-activation| of the hidden layers: a sample this close to a ReLU kink can take the
  // other branch in float, so the references keep their samples away from it.
  double kink_margin(const Eigen::VectorXd& x) const {
    const auto z = pre(x);
    double m = INFINITY;
    for (int l = 1; l < layers(); ++l) m = std::min(m, z[l].cwiseAbs().minCoeff());
    return m;
  }
  // d output / d theta in Mlp's flat layout (per layer: W column-major, then b).
  Eigen::VectorXd gradient(const Eigen::VectorXd& x) const {
    const auto z = pre(x);
    const int L = layers();
    std::vector<Eigen::VectorXd> a(L + 1);
    a[0] = x;
    for (int l = 1; l < L; ++l) a[l] = z[l].cwiseMax(0.0);
    Eigen::VectorXd d(1);
    d(0) = tanh_head ? 1.0 - std::tanh(z[L](0)) * std::tanh(z[L](0)) : 1.0;
    std::vector<Eigen::VectorXd> delta(L + 1);
    delta[L] = d;
    for (int l = L; l > 1; --l) {
      delta[l - 1] = W[l].transpose() * delta[l];
      for (int i = 0; i < delta[l - 1].size(); ++i)
        if (!(z[l - 1](i) > 0.0)) delta[l - 1](i) = 0.0;
    }
    Eigen::VectorXd g(num_params());
    int off = 0;
    for (int l = 1; l <= L; ++l) {
      const Eigen::MatrixXd gw = delta[l] * a[l - 1].transpose();
      g.segment(off, gw.size()) = Eigen::Map<const Eigen::VectorXd>(gw.data(), gw.size());
      off += static_cast<int>(gw.size());
      g.segment(off, delta[l].size()) = delta[l];
      off += static_cast<int>(delta[l].size());
    }
    return g;
  }
};

// Random float inputs (columns), each at least `margin` away from every hidden ReLU kink of `net`.
inline Eigen::MatrixXf inputs_away_from_kinks(const DoubleMlp& net, Rng& rng, int dim, int n, double scale,
                                              double margin = 1e-4) {
  Eigen::MatrixXf x(dim, n);
  for (int j = 0; j < n; ++j) {
    do {
      for (int i = 0; i < dim; ++i) x(i, j) = static_cast<float>(scale * rng.normal());
    } while (net.kink_margin(x.col(j).cast<double>()) < margin);
  }
  return x;
}

// Influence from explicit per-sample gradients: G's rows are the gradients of the reference inputs,
// K = G G^T, delta = kappa tr(K) / M, and a dense double solve of K + delta I.
struct ExplicitInfluence {
  Eigen::MatrixXd G, K, inv;   // inv = (K + delta I)^-1
  double delta = 0.0;

  ExplicitInfluence(const DoubleMlp& net, const Eigen::MatrixXf& ref, double kappa) {
    const int M = static_cast<int>(ref.cols());
    G.resize(M, net.num_params());
    for (int i = 0; i < M; ++i) G.row(i) = net.gradient(ref.col(i).cast<double>()).transpose();
    K = G * G.transpose();
    delta = kappa * K.trace() / M;
    Eigen::MatrixXd A = K;
    A.diagonal().array() += delta;
    inv = A.ldlt().solve(Eigen::MatrixXd::Identity(M, M));
  }
  // u_i = [K (K + delta I)^-1]_ii for reference member i.
  double in_reference(int i) const { return (K * inv)(i, i); }
  // u(x) = (||g||^2 - k^T (K + delta I)^-1 k) / delta, k = G g.
  double query(const DoubleMlp& net, const Eigen::VectorXf& x) const {
    const Eigen::VectorXd g = net.gradient(x.cast<double>());
    const Eigen::VectorXd k = G * g;
    return (g.squaredNorm() - k.dot(inv * k)) / delta;
  }
};

}  // namespace usc::ref
