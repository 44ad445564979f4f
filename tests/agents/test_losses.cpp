// Finite-difference checks of every loss gradient: TD, CSC, USC (u, mu, sigma held fixed: they are
// detached by design), refinement, and the actor loss through the critics' input gradients.
#include <gtest/gtest.h>

#include "agents/actor_loss.h"
#include "agents/cost_losses.h"
#include "agents/refinement.h"
#include "agents/nn/shared_state_pass.h"
#include "tests/agents/fd_check.h"

namespace usc {
namespace {

constexpr int O = 4, M = 2, B = 12;

struct Fixture {
  Rng rng{21};
  AgentConfig cfg;
  Mlp q{{O + M, 10, 8, 1}, Head::Linear};
  MlpWork w;
  Eigen::MatrixXf S, A, X;
  Eigen::RowVectorXf y;
  Fixture() {
    cfg.obs_dim = O;
    cfg.act_dim = M;
    q.init(rng, 2.0f);   // a wide spread of Q: sigma of the z-scores near 1
    q.prepare(w, B);
    S = test::random_matrix(rng, O, B);
    A = test::random_matrix(rng, M, B, 0.5).cwiseMax(-1.0f).cwiseMin(1.0f);
    X.resize(O + M, B);
    X << S, A;
    y = test::random_matrix(rng, 1, B);
  }
  void set_input() { w.input() = X; }
};

TEST(Losses, TdGradient) {
  Fixture f;
  f.set_input();
  f.q.zero_grads();
  td_loss(f.q, f.w, f.y, true);
  const Eigen::VectorXf g = f.q.grads();
  test::expect_gradient_matches(f.q.params(), g, [&] { f.set_input(); return td_loss(f.q, f.w, f.y, false); });
}

TEST(Losses, SharedStatePassEqualsPlainForwardAndGradient) {
  Fixture f;
  const int N = 3;
  SharedStatePass pass;
  pass.prepare(f.q, O, B, N);
  test::random_matrix(f.rng, M, N * B);
  pass.actions() = test::random_matrix(f.rng, M, N * B).cwiseMax(-1.0f).cwiseMin(1.0f);
  pass.forward(f.q, f.S);
  MlpWork plain;
  f.q.prepare(plain, N * B);
  for (int j = 0; j < N; ++j) {
    plain.input().block(0, j * B, O, B) = f.S;
    plain.input().block(O, j * B, M, B) = pass.actions().middleCols(j * B, B);
  }
  f.q.forward(plain);
  EXPECT_LT((plain.output() - pass.output()).cwiseAbs().maxCoeff(), 1e-5f);
  const Eigen::MatrixXf up = test::random_matrix(f.rng, 1, N * B);
  f.q.zero_grads();
  pass.output_grad() = up;
  pass.backward(f.q, f.S);
  const Eigen::VectorXf g1 = f.q.grads();
  f.q.zero_grads();
  plain.output_grad() = up;
  f.q.backward(plain, false);
  EXPECT_LT((g1 - f.q.grads()).norm(), 1e-4f * (1 + g1.norm()));
}

TEST(Losses, CscGradient) {
  for (const char* ood : {"uniform", "policy", "hinge"}) {
    Fixture f;
    f.cfg.csc_gap_margin = std::string(ood) == "hinge" ? 0.05 : 0.0;   // the hinge cuts some samples out
    if (std::string(ood) == "hinge") ood = "uniform";
    f.cfg.csc_alpha = 0.7;
    f.cfg.csc_n_actions = 5;
    f.cfg.csc_temperature = 0.5;
    f.cfg.csc_ood = ood;
    CscLoss loss;
    loss.prepare(f.q, f.cfg, B);
    loss.draw_actions(f.rng, &f.A);
    UpdateStats st;
    f.set_input();
    f.q.zero_grads();
    loss.evaluate(f.q, f.w, f.S, f.y, true, st);
    const Eigen::VectorXf g = f.q.grads();
    test::expect_gradient_matches(f.q.params(), g, [&] {
      f.set_input();
      return loss.evaluate(f.q, f.w, f.S, f.y, false, st);
    });
  }
}

TEST(Losses, UscGradientWithDetachedTermsFixed) {
  for (double sign : {1.0, -1.0}) {
    for (bool lme : {false, true}) {
      Fixture f;
      f.cfg.usc_penalty_batch = lme ? 6 : 0;   // penalty on a sub-batch of 6 of the 12, or on all
      f.cfg.usc_penalty_sign = sign;
      f.cfg.usc_n_actions = 6;
      f.cfg.usc_log_mean_exp = lme;
      f.cfg.usc_kappa = 0.05;   // larger u: a larger penalty to check
      UscLoss loss;
      loss.prepare(f.q, f.cfg, B);
      loss.draw_actions(f.rng);
      UpdateStats st;
      f.set_input();
      f.q.zero_grads();
      loss.evaluate(f.q, f.w, f.S, f.y, true, st);
      ASSERT_GT(st.mean_u, 0.0);
      ASSERT_EQ(loss.detached().u.size(), lme ? 6 : B);
      const UscDetached fixed = loss.detached();
      const Eigen::VectorXf g = f.q.grads();
      // The same gradient when the detached values are passed in.
      f.set_input();
      f.q.zero_grads();
      loss.evaluate(f.q, f.w, f.S, f.y, true, st, nullptr, &fixed);
      EXPECT_LT((f.q.grads() - g).norm(), 1e-6f * (1 + g.norm()));
      // Step 1e-3: the z-scores curve the penalty strongly (larger h), float rounding (smaller h).
      test::expect_gradient_matches(f.q.params(), g, [&] {
        f.set_input();
        return loss.evaluate(f.q, f.w, f.S, f.y, false, st, nullptr, &fixed);
      }, 60, 1e-3, 2e-2, 2e-4, 7, 2);   // ~50 ReLU columns per unit: allow two kinks
    }
  }
}

TEST(Losses, UscHingedGradient) {
  for (double sign : {1.0, -1.0}) {
    Fixture f;
    f.cfg.usc_penalty_sign = sign;
    f.cfg.usc_penalty_margin = 0.3;
    f.cfg.usc_kappa = 0.05;
    UscLoss loss;
    loss.prepare(f.q, f.cfg, B);
    loss.draw_actions(f.rng);
    UpdateStats st;
    f.set_input();
    f.q.zero_grads();
    loss.evaluate(f.q, f.w, f.S, f.y, true, st);
    const UscDetached fixed = loss.detached();
    const Eigen::VectorXf g = f.q.grads();
    test::expect_gradient_matches(f.q.params(), g, [&] {
      f.set_input();
      return loss.evaluate(f.q, f.w, f.S, f.y, false, st, nullptr, &fixed);
    }, 60, 1e-3, 2e-2, 2e-4, 7, 2);
  }
}

TEST(Losses, UscReplayReferenceGradient) {
  Fixture f;
  f.cfg.usc_reference = "replay";
  f.cfg.usc_reference_size = 20;
  UscLoss loss;
  loss.prepare(f.q, f.cfg, B);
  loss.draw_actions(f.rng);
  const Eigen::MatrixXf ref = test::random_matrix(f.rng, O + M, 20);
  UpdateStats st;
  f.set_input();
  f.q.zero_grads();
  loss.evaluate(f.q, f.w, f.S, f.y, true, st, &ref);
  EXPECT_GT(st.mean_u, 0.0);
  const UscDetached fixed = loss.detached();
  const Eigen::VectorXf g = f.q.grads();
  test::expect_gradient_matches(f.q.params(), g, [&] {
    f.set_input();
    return loss.evaluate(f.q, f.w, f.S, f.y, false, st, &ref, &fixed);
  }, 60, 1e-3);
}

TEST(Losses, RefinementGradient) {
  Fixture f;
  MlpWork sub, pool;
  f.q.prepare(sub, 5);
  f.q.prepare(pool, B);
  const Eigen::MatrixXf xs = f.X.leftCols(5);
  const Eigen::RowVectorXf ys = f.y.head(5);
  const Eigen::RowVectorXf qprev = test::random_matrix(f.rng, 1, B);
  auto eval = [&](bool grad) {
    sub.input() = xs;
    pool.input() = f.X;
    return refinement_loss(f.q, sub, ys, &pool, &qprev, 0.8, grad);
  };
  f.q.zero_grads();
  eval(true);
  const Eigen::VectorXf g = f.q.grads();
  test::expect_gradient_matches(f.q.params(), g, [&] { return eval(false); });
}

TEST(Losses, ActorGradientThroughCriticInputs) {
  for (bool with_cost : {false, true}) {
    Fixture f;
    Mlp actor({O, 8, M}, Head::Tanh);
    actor.init(f.rng, 0.8f);
    Mlp qr({O + M, 10, 8, 1}, Head::Linear);
    qr.init(f.rng, 0.5f);
    MlpWork aw, qw;
    actor.prepare(aw, B);
    qr.prepare(qw, B);
    auto eval = [&](bool grad) {
      aw.input() = f.S;
      actor.forward(aw);
      return actor_loss(actor, aw, qr, f.q, qw, f.S, 0.7f, with_cost, grad);
    };
    actor.zero_grads();
    qr.zero_grads();
    f.q.zero_grads();
    eval(true);
    EXPECT_EQ(qr.grads().norm(), 0.0f);   // critics untouched
    EXPECT_EQ(f.q.grads().norm(), 0.0f);
    const Eigen::VectorXf g = actor.grads();
    test::expect_gradient_matches(actor.params(), g, [&] { return eval(false); });
  }
}

}  // namespace
}  // namespace usc
