// Gram-trick influence against brute force: per-sample gradients stacked into G and a dense P x P solve.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "agents/nn/adam.h"
#include "agents/nn/influence.h"
#include "tests/agents/fd_check.h"

namespace usc {
namespace {

// Per-sample gradient of the scalar output at column j of x (one-column backward).
Eigen::VectorXd sample_gradient(Mlp& net, const Eigen::VectorXf& x) {
  MlpWork w;
  net.prepare(w, 1);
  w.input() = x;
  net.forward(w);
  w.output_grad().setOnes();
  net.zero_grads();
  net.backward(w, false);
  return net.grads().cast<double>();
}

// Unit-upstream workspace over the columns of x.
void unit_backprop(const Mlp& net, MlpWork& w, const Eigen::MatrixXf& x) {
  net.prepare(w, static_cast<int>(x.cols()));
  w.input() = x;
  net.forward(w);
  w.output_grad().setOnes();
  net.backprop(w, false);
}

struct Brute {
  Eigen::MatrixXd G;   // M x P
  double delta;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Brute(Mlp& net, const Eigen::MatrixXf& ref, double kappa) {
    G.resize(ref.cols(), net.num_params());
    for (int i = 0; i < ref.cols(); ++i) G.row(i) = sample_gradient(net, ref.col(i)).transpose();
    delta = kappa * (G * G.transpose()).trace() / ref.cols();
    Eigen::MatrixXd H = G.transpose() * G;
    H.diagonal().array() += delta;
    llt.compute(H);
  }
  double u(Mlp& net, const Eigen::VectorXf& x) {
    const Eigen::VectorXd g = sample_gradient(net, x);
    return g.dot(llt.solve(g));
  }
};

class InfluenceTest : public ::testing::TestWithParam<Head> {};

TEST_P(InfluenceTest, GramTrickMatchesDenseSolve) {
  Rng rng(11);
  Mlp net({3, 8, 6, 1}, GetParam());   // P = 93
  net.init(rng, 0.5f);
  const int M = 24;
  const Eigen::MatrixXf ref = test::random_matrix(rng, 3, M);
  const Eigen::MatrixXf qry = test::random_matrix(rng, 3, 7, 2.0);
  for (double kappa : {0.1, 1.0}) {
    Brute brute(net, ref, kappa);
    MlpWork rw, qw;
    unit_backprop(net, rw, ref);
    unit_backprop(net, qw, qry);
    GramInfluence inf;
    inf.build(net, rw, M, kappa);
    // K equals G G^T.
    const Eigen::MatrixXd K = brute.G * brute.G.transpose();
    EXPECT_LT((inf.gram().cast<double>() - K).norm() / K.norm(), 1e-5);
    EXPECT_NEAR(inf.delta() / brute.delta, 1.0, 1e-5);
    Eigen::VectorXf u;
    inf.in_reference(u);
    for (int i = 0; i < M; ++i) {
      const double b = brute.u(net, ref.col(i));
      EXPECT_NEAR(u(i), b, 1e-4 * std::max(1.0, std::abs(b))) << "reference sample " << i;
      EXPECT_GE(u(i), 0.0f);
      EXPECT_LT(u(i), 1.0f);
    }
    inf.query(net, rw, qw, 7, u);
    for (int j = 0; j < 7; ++j) {
      const double b = brute.u(net, qry.col(j));
      EXPECT_NEAR(u(j) / b, 1.0, 1e-4) << "query sample " << j;
    }
    // The query form applied to a reference member gives its in-reference value.
    MlpWork one;
    unit_backprop(net, one, ref.leftCols(2));
    Eigen::VectorXf uq, ur;
    inf.query(net, rw, one, 2, uq);
    inf.in_reference(ur);
    EXPECT_NEAR(uq(0), ur(0), 1e-4);
    EXPECT_NEAR(uq(1), ur(1), 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Heads, InfluenceTest, ::testing::Values(Head::Linear, Head::Tanh));

TEST(Influence, InReferenceScoresInUnitInterval) {
  Rng rng(2);
  Mlp net({74, 64, 64, 1}, Head::Linear);
  net.init(rng, 3e-3f);
  MlpWork w;
  unit_backprop(net, w, test::random_matrix(rng, 74, 256));
  GramInfluence inf;
  for (double kappa : {0.01, 0.1, 1.0}) {
    inf.build(net, w, 256, kappa);
    Eigen::VectorXf u;
    inf.in_reference(u);
    EXPECT_GE(u.minCoeff(), 0.0f);
    EXPECT_LT(u.maxCoeff(), 1.0f);
    // Effective degrees of freedom sum_i u_i = sum_k lambda_k / (lambda_k + delta) < M.
    EXPECT_LT(u.sum(), 256.0f);
  }
}

TEST(Influence, LargerFarFromTheData) {
  // Toy regression y = sin(2x) on x in [-1, 1]; u at queries inside the data range vs far outside.
  Rng rng(4);
  Mlp net({1, 32, 32, 1}, Head::Linear);
  net.init(rng, 0.1f);
  const int M = 64;
  Eigen::MatrixXf x(1, M);
  Eigen::RowVectorXf y(M);
  for (int i = 0; i < M; ++i) { x(0, i) = -1.0f + 2.0f * i / (M - 1); y(i) = std::sin(2 * x(0, i)); }
  MlpWork w;
  net.prepare(w, M);
  Adam opt;
  opt.init(net.num_params(), 1e-2f);
  for (int it = 0; it < 400; ++it) {
    w.input() = x;
    net.forward(w);
    w.output_grad() = (w.output() - y) / M;
    net.zero_grads();
    net.backward(w, false);
    opt.step(net.params(), net.grads());
  }
  unit_backprop(net, w, x);
  GramInfluence inf;
  inf.build(net, w, M, 0.1);
  Eigen::MatrixXf q(1, 4);
  q << 0.1f, -0.5f, 3.0f, -4.0f;
  MlpWork qw;
  unit_backprop(net, qw, q);
  Eigen::VectorXf u;
  inf.query(net, w, qw, 4, u);
  EXPECT_GT(std::min(u(2), u(3)), 5.0f * std::max(u(0), u(1))) << u.transpose();
}

}  // namespace
}  // namespace usc
