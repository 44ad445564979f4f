// MLP: forward shapes, parameter and input gradients by finite differences, Adam, Polyak.
#include <gtest/gtest.h>

#include "agents/nn/adam.h"
#include "agents/nn/mlp.h"
#include "tests/agents/fd_check.h"

namespace usc {
namespace {

// Loss = sum_ij c_ij * out_ij with fixed random weights c (any linear functional of the output).
double weighted_output(const Mlp& net, MlpWork& w, const Eigen::MatrixXf& x, const Eigen::MatrixXf& c) {
  w.input() = x;
  net.forward(w);
  return (w.output().cast<double>().array() * c.cast<double>().array()).sum();
}

void check_net(Head head) {
  Rng rng(3);
  Mlp net({5, 7, 6, 3}, head);
  net.init(rng, 0.5f);
  MlpWork w;
  net.prepare(w, 9);
  const Eigen::MatrixXf x = test::random_matrix(rng, 5, 9);
  const Eigen::MatrixXf c = test::random_matrix(rng, 3, 9);
  weighted_output(net, w, x, c);
  w.output_grad() = c;
  net.zero_grads();
  net.backward(w, true);
  const Eigen::VectorXf g = net.grads();
  const Eigen::MatrixXf dx = w.delta[0];
  test::expect_gradient_matches(net.params(), g, [&] { return weighted_output(net, w, x, c); });

  // Input gradient.
  Eigen::MatrixXf xp = x;
  Eigen::VectorXf flat = Eigen::Map<const Eigen::VectorXf>(x.data(), x.size());
  Eigen::VectorXf dflat = Eigen::Map<const Eigen::VectorXf>(dx.data(), dx.size());
  test::expect_gradient_matches(flat, dflat, [&] {
    xp = Eigen::Map<const Eigen::MatrixXf>(flat.data(), 5, 9);
    return weighted_output(net, w, xp, c);
  });
}

TEST(Mlp, LinearHeadGradientsMatchFiniteDifferences) { check_net(Head::Linear); }
TEST(Mlp, TanhHeadGradientsMatchFiniteDifferences) { check_net(Head::Tanh); }

TEST(Mlp, AnyDepthAndTanhHeadBounded) {
  Rng rng(1);
  for (auto sizes : {std::vector<int>{4, 1}, std::vector<int>{4, 3, 2}, std::vector<int>{4, 8, 8, 8, 2}}) {
    Mlp net(sizes, Head::Tanh);
    net.init(rng, 3.0f);
    MlpWork w;
    net.prepare(w, 11);
    w.input() = test::random_matrix(rng, 4, 11, 10.0);
    net.forward(w);
    ASSERT_EQ(w.output().rows(), sizes.back());
    EXPECT_LE(w.output().cwiseAbs().maxCoeff(), 1.0f);
  }
}

TEST(Mlp, ScaledDeltasEqualPerSampleUpstream) {
  Rng rng(5);
  Mlp net({3, 6, 1}, Head::Linear);
  net.init(rng, 0.3f);
  MlpWork w;
  net.prepare(w, 4);
  w.input() = test::random_matrix(rng, 3, 4);
  net.forward(w);
  Eigen::RowVectorXf c(4);
  c << 0.5f, -2.0f, 0.0f, 3.0f;
  w.output_grad() = c;
  net.zero_grads();
  net.backward(w, false);
  const Eigen::VectorXf direct = net.grads();
  w.output_grad().setOnes();
  net.backprop(w, false);
  Mlp::scale_deltas(w, c);
  net.zero_grads();
  net.accumulate_grads(w);
  EXPECT_LT((net.grads() - direct).norm(), 1e-5f * (1 + direct.norm()));
}

TEST(Adam, MinimisesAQuadratic) {
  Eigen::VectorXf p = Eigen::VectorXf::Constant(4, 3.0f), g(4);
  Adam opt;
  opt.init(4, 0.05f);
  for (int i = 0; i < 500; ++i) {
    g = 2.0f * (p.array() - 1.0f).matrix();
    opt.step(p, g);
  }
  EXPECT_LT((p.array() - 1.0f).abs().maxCoeff(), 0.05f);
}

TEST(Adam, FirstStepIsLearningRateTimesSign) {
  Eigen::VectorXf p = Eigen::VectorXf::Zero(2), g(2);
  g << 10.0f, -0.001f;
  Adam opt;
  opt.init(2, 0.01f);
  opt.step(p, g);
  EXPECT_NEAR(p(0), -0.01f, 1e-5f);
  EXPECT_NEAR(p(1), 0.01f, 1e-4f);
}

TEST(Polyak, MovesTargetByTau) {
  Mlp a({2, 3, 1}, Head::Linear), b({2, 3, 1}, Head::Linear);
  a.params().setConstant(1.0f);
  b.params().setZero();
  polyak(b, a, 0.25f);
  EXPECT_FLOAT_EQ(b.params()(0), 0.25f);
  polyak(b, a, 0.25f);
  EXPECT_FLOAT_EQ(b.params()(3), 0.4375f);
}

TEST(ClipGradNorm, ScalesOnlyLargeGradients) {
  Mlp a({2, 1}, Head::Linear);
  a.grads().setConstant(3.0f);   // 3 params: norm 3 sqrt(3)
  clip_grad_norm(a, 100.0f);
  EXPECT_FLOAT_EQ(a.grads()(0), 3.0f);
  clip_grad_norm(a, 1.0f);
  EXPECT_NEAR(a.grads().norm(), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace usc
