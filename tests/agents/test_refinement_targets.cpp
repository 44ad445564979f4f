// Refiner (refinement.h) on hand-built pools whose uncertain set, confident set, neighbours, weights and
// targets are worked out by hand, then on a random pool against a literal double re-implementation of
// steps 2-4; whether the step is accepted (`refined`), and the backtracking by halves to the first
// admissible step against deviations computed independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "agents/nn/adam.h"
#include "agents/refinement.h"
#include "tests/agents/double_reference.h"

namespace usc {
namespace {

// Q(s, a) = 3 s - 2 a + 0.5: a one-layer critic whose values are known exactly.
Mlp linear_critic() {
  Mlp q({2, 1}, Head::Linear);
  q.W(1)(0, 0) = 3.0f;
  q.W(1)(0, 1) = -2.0f;
  q.b(1)(0) = 0.5f;
  return q;
}
double q_lin(double s, double a) { return 3.0 * s - 2.0 * a + 0.5; }

// Running statistics with the given mean and (n - 1) standard deviation of each observation row.
RunningStats stats_with(const std::vector<double>& mean, const std::vector<double>& sd) {
  RunningStats st;
  st.init(static_cast<int>(mean.size()));
  st.n = 10;
  for (size_t i = 0; i < mean.size(); ++i) {
    st.mean(i) = mean[i];
    st.m2(i) = sd[i] * sd[i] * (st.n - 1);
  }
  return st;
}

AgentConfig refine_config(int obs, int act, int n, int k, double rho) {
  AgentConfig cfg;
  cfg.obs_dim = obs;
  cfg.act_dim = act;
  cfg.usc_refine_n = n;
  cfg.usc_refine_k = k;
  cfg.usc_refine_rho = rho;
  cfg.usc_refine_rho_scale = "absolute";   // these tests pin the mechanics in absolute units
  cfg.usc_refine_pool = "batch";
  return cfg;
}

double weight(double d) { return 1.0 / (d + 1e-6); }

TEST(RefinementTargets, HandBuiltPoolNeighboursWeightsAndTargets) {
  // Observation standardised by mean 0, std 10; the action as it is. Columns (s, a):
  Eigen::MatrixXf X(2, 9);
  X << 0.0f, 50.0f, 0.0f, 5.0f, 0.2f, 50.0f, 49.0f, 52.0f, 0.0f,
       0.0f, 0.5f, 0.3f, 0.0f, 0.9f, 0.4f, 0.5f, 0.5f, -0.35f;
  Eigen::VectorXf u(9);
  u << 0.9f, 0.8f, 0.1f, 0.2f, 0.3f, 0.5f, 0.6f, 0.05f, 0.7f;
  // Top-2 by u: 0 then 1. Median of the 9 scores: 0.5, so C = {2, 3, 4, 5, 7}; 6 and 8 lie above it.
  // Standardised distances, k = 2:
  //   sample 0: to 2 = 0.3, to 3 = 0.5 (raw 5: in raw space 4 at 0.92 would beat it), to 8 = 0.35 (not in C)
  //   sample 1: to 5 = 0.1, to 7 = 0.2, to 6 = 0.1 (not in C)
  const RunningStats stats = stats_with({0.0}, {10.0});
  Mlp q = linear_critic();
  Refiner r;
  r.prepare(q, refine_config(1, 1, 2, 2, 1e9), 9);
  Adam opt;
  opt.init(q.num_params(), 1e-3f);
  UpdateStats st;
  r.run(q, opt, X, u, stats, st);

  ASSERT_EQ(r.refined(), (std::vector<int>{0, 1}));
  const double y0 = (weight(0.3) * q_lin(0.0, 0.3) + weight(0.5) * q_lin(5.0, 0.0)) / (weight(0.3) + weight(0.5));
  const double y1 = (weight(0.1) * q_lin(50.0, 0.4) + weight(0.2) * q_lin(52.0, 0.5)) / (weight(0.1) + weight(0.2));
  ASSERT_EQ(r.targets().size(), 2);
  EXPECT_NEAR(r.targets()(0), y0, 2e-3);
  EXPECT_NEAR(r.targets()(1), y1, 2e-3);
  EXPECT_EQ(st.refined, 2);   // the trust region (rho = 1e9) admits the step
  EXPECT_NEAR(st.refine_gap_before, 0.5 * (std::abs(y0 - q_lin(0.0, 0.0)) + std::abs(y1 - q_lin(50.0, 0.5))), 2e-3);
  EXPECT_LT(st.refine_gap_after, st.refine_gap_before);
}

TEST(RefinementTargets, UncertainSamplesAreNeverTheirOwnNeighbours) {
  // n = 3 of 5 reaches below the median (0.3): sample 2 is in U, so C = {3, 4} although u_2 <= median.
  Eigen::MatrixXf X(2, 5);
  X << 0.0f, 0.0f, 0.0f, 0.0f, 0.0f,
       0.0f, 0.1f, 0.05f, 0.9f, -0.8f;
  Eigen::VectorXf u(5);
  u << 0.5f, 0.4f, 0.3f, 0.2f, 0.1f;
  Mlp q = linear_critic();
  Refiner r;
  r.prepare(q, refine_config(1, 1, 3, 5, 1e9), 5);   // k = 5 > |C|: every confident sample is used
  Adam opt;
  opt.init(q.num_params(), 1e-3f);
  UpdateStats st;
  r.run(q, opt, X, u, stats_with({0.0}, {1.0}), st);
  ASSERT_EQ(r.refined(), (std::vector<int>{0, 1, 2}));
  const double q3 = q_lin(0.0, 0.9), q4 = q_lin(0.0, -0.8);
  const double a[3] = {0.0, 0.1, 0.05};
  for (int i = 0; i < 3; ++i) {
    const double w3 = weight(std::abs(a[i] - 0.9)), w4 = weight(std::abs(a[i] + 0.8));
    EXPECT_NEAR(r.targets()(i), (w3 * q3 + w4 * q4) / (w3 + w4), 1e-5) << "refined sample " << i;
  }
}

TEST(RefinementTargets, TiesInUncertaintyGoToTheLowerIndex) {
  Eigen::MatrixXf X = Eigen::MatrixXf::Zero(2, 6);
  for (int i = 0; i < 6; ++i) X(1, i) = 0.1f * i;
  Eigen::VectorXf u(6);
  u << 0.2f, 0.7f, 0.2f, 0.7f, 0.1f, 0.7f;
  Mlp q = linear_critic();
  Refiner r;
  r.prepare(q, refine_config(1, 1, 2, 1, 1e9), 6);
  Adam opt;
  opt.init(q.num_params(), 1e-3f);
  UpdateStats st;
  r.run(q, opt, X, u, stats_with({0.0}, {1.0}), st);
  EXPECT_EQ(r.refined(), (std::vector<int>{1, 3}));
}

// Steps 2-4 of refinement.h written out in double: ranking, lower median, confident set, standardised
// distances, k nearest (ties to the lower index), inverse-distance weights.
std::vector<double> reference_targets(const Mlp& q, const Eigen::MatrixXf& X, const Eigen::VectorXf& u,
                                      const RunningStats& stats, int obs, int n, int k) {
  const int B = static_cast<int>(X.cols());
  std::vector<int> order(B);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return u(a) > u(b); });
  std::vector<float> sorted(u.data(), u.data() + B);
  std::sort(sorted.begin(), sorted.end());
  const float median = sorted[(B - 1) / 2];
  std::vector<bool> confident(B);
  for (int i = 0; i < B; ++i) confident[i] = u(i) <= median;
  for (int a = 0; a < n; ++a) confident[order[a]] = false;
  Eigen::MatrixXd Z = X.cast<double>();
  for (int r = 0; r < obs; ++r) Z.row(r) = (Z.row(r).array() - stats.mean(r)) / stats.std(r);
  const ref::DoubleMlp d(q);
  std::vector<double> y;
  for (int a = 0; a < n; ++a) {
    const int i = order[a];
    std::vector<std::pair<double, int>> cand;
    for (int j = 0; j < B; ++j)
      if (confident[j]) cand.push_back({(Z.col(i) - Z.col(j)).norm(), j});
    std::sort(cand.begin(), cand.end());
    double ws = 0.0, wy = 0.0;
    for (int t = 0; t < std::min<int>(k, static_cast<int>(cand.size())); ++t) {
      ws += weight(cand[t].first);
      wy += weight(cand[t].first) * d.output(X.col(cand[t].second).cast<double>());
    }
    y.push_back(wy / ws);
  }
  return y;
}

TEST(RefinementTargets, RandomPoolMatchesALiteralReimplementation) {
  constexpr int O = 3, A = 2, B = 40;
  Rng rng(77);
  Mlp q({O + A, 16, 16, 1}, Head::Linear);
  q.init(rng, 1.0f);
  Eigen::MatrixXf X(O + A, B);
  for (int j = 0; j < B; ++j)
    for (int i = 0; i < O + A; ++i)
      X(i, j) = static_cast<float>(i < O ? 4.0 + 3.0 * i * rng.normal() : rng.uniform(-1.0, 1.0));
  Eigen::VectorXf u(B);
  for (int i = 0; i < B; ++i) u(i) = static_cast<float>(rng.uniform());
  const RunningStats stats = stats_with({4.0, 4.5, 3.0}, {0.5, 3.0, 6.0});
  for (int k : {1, 5}) {
    Mlp qk = q;
    const std::vector<double> want = reference_targets(qk, X, u, stats, O, 8, k);
    Refiner r;
    r.prepare(qk, refine_config(O, A, 8, k, 1e9), B);
    Adam opt;
    opt.init(qk.num_params(), 1e-3f);
    UpdateStats st;
    r.run(qk, opt, X, u, stats, st);
    EXPECT_EQ(st.refined, 8);
    for (int a = 0; a < 8; ++a)
      EXPECT_NEAR(r.targets()(a), want[a], 1e-4 * (1.0 + std::abs(want[a]))) << "k " << k << ", target " << a;
  }
}

// Mean squared deviation on the pool between two parameter vectors of the same network, in double.
double deviation(const Mlp& shape, const Eigen::VectorXf& theta, const Eigen::VectorXf& theta_prev,
                 const Eigen::MatrixXf& X) {
  Mlp a = shape, b = shape;
  a.params() = theta;
  b.params() = theta_prev;
  const ref::DoubleMlp da(a), db(b);
  double s = 0.0;
  for (int j = 0; j < X.cols(); ++j) {
    const double e = da.output(X.col(j).cast<double>()) - db.output(X.col(j).cast<double>());
    s += e * e;
  }
  return s / static_cast<double>(X.cols());
}

TEST(RefinementTargets, BacktracksByHalvesToTheFirstAdmissibleStep) {
  constexpr int O = 3, A = 2, B = 32;
  Rng rng(5);
  Mlp q0({O + A, 16, 16, 1}, Head::Linear);
  q0.init(rng, 1.0f);
  Eigen::MatrixXf X(O + A, B);
  for (int j = 0; j < B; ++j)
    for (int i = 0; i < O + A; ++i) X(i, j) = static_cast<float>(i < O ? rng.normal() : rng.uniform(-1.0, 1.0));
  Eigen::VectorXf u(B);
  for (int i = 0; i < B; ++i) u(i) = static_cast<float>(rng.uniform());
  const RunningStats stats = stats_with({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  auto run = [&](double rho, Mlp& q, UpdateStats& st) {
    AgentConfig cfg = refine_config(O, A, 6, 3, rho);
    Refiner r;
    r.prepare(q, cfg, B);
    Adam opt;
    opt.init(q.num_params(), 3e-2f);   // a big step, so that the trust region binds
    r.run(q, opt, X, u, stats, st);
  };
  // The whole step, unbounded.
  Mlp full = q0;
  UpdateStats st_full;
  run(1e9, full, st_full);
  const Eigen::VectorXf step = full.params() - q0.params();
  ASSERT_GT(step.norm(), 0.0f);
  std::vector<double> dev;   // deviation after h halvings
  for (int h = 0; h <= 5; ++h)
    dev.push_back(deviation(q0, q0.params() + std::ldexp(1.0f, -h) * step, q0.params(), X));
  EXPECT_NEAR(st_full.refine_deviation, dev[0], 1e-4 * dev[0]);
  ASSERT_GT(dev[1], dev[2]);
  ASSERT_GT(dev[2], dev[3]);
  // rho between the deviations of two and three halvings: exactly three are taken.
  Mlp bounded = q0;
  UpdateStats st;
  run(0.5 * (dev[2] + dev[3]), bounded, st);
  EXPECT_EQ(st.refined, 6);
  EXPECT_EQ(st.refine_halvings, 3.0);
  EXPECT_NEAR(st.refine_deviation, dev[3], 1e-4 * dev[3]);
  const Eigen::VectorXf want = q0.params() + 0.125f * step;
  EXPECT_LT((bounded.params() - want).cwiseAbs().maxCoeff(), 1e-6f * (1.0f + want.cwiseAbs().maxCoeff()));
  // Below the deviation of five halvings (the limit): the step is undone, refined = 0.
  Mlp undone = q0;
  run(0.5 * dev[5], undone, st);
  EXPECT_EQ(st.refined, 0);
  EXPECT_EQ(st.refine_deviation, 0.0);
  EXPECT_EQ(undone.params(), q0.params());
}

// With usc.refine_rho_scale = critic the bound is rho times the pool's variance of Q_prev (computed here
// from the double reference, not the code under test), and the kept step respects it.
TEST(RefinementTargets, CriticScaleBoundIsRhoTimesTheVarianceOfQPrev) {
  constexpr int O = 3, A = 2, B = 48;
  Rng rng(11);
  Mlp q({O + A, 16, 16, 1}, Head::Linear);
  q.init(rng, 1.0f);
  const ref::DoubleMlp dq(q);
  const Eigen::MatrixXf X = ref::inputs_away_from_kinks(dq, rng, O + A, B, 1.0);
  double mean = 0.0, var = 0.0;
  for (int j = 0; j < B; ++j) mean += dq.output(X.col(j).cast<double>()) / B;
  for (int j = 0; j < B; ++j) var += std::pow(dq.output(X.col(j).cast<double>()) - mean, 2) / B;
  ASSERT_GT(var, 1e-3);
  Eigen::VectorXf u(B);
  for (int i = 0; i < B; ++i) u(i) = static_cast<float>(rng.uniform());
  AgentConfig cfg = refine_config(O, A, 6, 3, 0.01);
  cfg.usc_refine_rho_scale = "critic";
  Refiner r;
  r.prepare(q, cfg, B);
  Adam opt;
  opt.init(q.num_params(), 3e-2f);   // a big step, so that the bound binds
  UpdateStats st;
  r.run(q, opt, X, u, stats_with({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}), st);
  EXPECT_NEAR(r.rho_used(), 0.01 * var, 1e-4 * 0.01 * var);
  EXPECT_EQ(st.refined, 6);
  EXPECT_LE(st.refine_deviation, r.rho_used());
  EXPECT_GT(st.refine_deviation, 0.25 * r.rho_used()) << "the big step was cut back to the bound, not far below";
}

// The replay pool (usc.refine_pool = replay): its u is the query form against the penalty sub-batch's
// Gram on the critic as it is, checked against explicit per-sample gradients and a double solve; U is
// the top-n of the pool by that u.
TEST(RefinementTargets, ReplayPoolScoresAreTheQueryFormAgainstTheSubBatch) {
  constexpr int O = 3, A = 2, P = 24, R = 96;
  Rng rng(12);
  Mlp q({O + A, 16, 16, 1}, Head::Linear);
  q.init(rng, 0.8f);
  const ref::DoubleMlp dq(q);
  const Eigen::MatrixXf K_inputs = ref::inputs_away_from_kinks(dq, rng, O + A, P, 1.0);
  const Eigen::MatrixXf X = ref::inputs_away_from_kinks(dq, rng, O + A, R, 1.5);
  AgentConfig cfg = refine_config(O, A, 8, 3, 1e9);
  cfg.usc_refine_pool = "replay";
  cfg.usc_refine_pool_size = R;
  cfg.usc_penalty_batch = P;
  cfg.batch = 64;
  Refiner r;
  r.prepare(q, cfg, R);
  Adam opt;
  opt.init(q.num_params(), 1e-3f);
  UpdateStats st;
  r.run_replay(q, opt, K_inputs, X, stats_with({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}), st);
  const ref::ExplicitInfluence brute(dq, K_inputs, cfg.usc_kappa);
  ASSERT_EQ(r.pool_u().size(), R);
  std::vector<double> b(R);
  for (int j = 0; j < R; ++j) {
    b[j] = brute.query(dq, X.col(j));
    EXPECT_NEAR(r.pool_u()(j), b[j], 2e-4 * std::max(1.0, b[j])) << "pool sample " << j;
  }
  std::vector<int> idx(R);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int x, int y) { return b[x] > b[y]; });
  std::vector<int> top(idx.begin(), idx.begin() + 8), got = r.refined();
  std::sort(top.begin(), top.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(top, got);
  EXPECT_EQ(st.refined, 8);
  EXPECT_LT(st.refine_gap_after, st.refine_gap_before);
}

}  // namespace
}  // namespace usc
