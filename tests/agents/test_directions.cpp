// Direction tests (reference G): which way each conservative term moves Q_C at random (out-of-
// distribution) actions relative to the data actions, against a TD-only control; refinement moves
// the uncertain samples toward their neighbours' values within the trust region.
#include <gtest/gtest.h>

#include "agents/nn/adam.h"
#include "agents/cost_losses.h"
#include "agents/refinement.h"
#include "tests/agents/fd_check.h"

namespace usc {
namespace {

constexpr int O = 3, M = 2, B = 64;

enum class Term { TdOnly, Csc, UscWritten, UscFlipped };

// Mean over states of [mean_j Q(s, a'_j) - Q(s, a_data)], a'_j fresh uniform actions.
double ood_gap(Mlp& q, const Eigen::MatrixXf& S, const Eigen::MatrixXf& A) {
  Rng r(1234);
  MlpWork w;
  q.prepare(w, B);
  w.input() << S, A;
  q.forward(w);
  const double data = w.output().mean();
  double ood = 0;
  for (int j = 0; j < 8; ++j) {
    Eigen::MatrixXf a(M, B);
    draw_uniform_actions(r, a.block(0, 0, M, B));
    w.input() << S, a;
    q.forward(w);
    ood += w.output().mean() / 8;
  }
  return ood - data;
}

double gap_change(Term term, double csc_margin = 1.0, int steps = 30, bool absolute = false) {
  Rng rng(5);
  AgentConfig cfg;
  cfg.obs_dim = O;
  cfg.act_dim = M;
  cfg.csc_alpha = 1.0;
  cfg.csc_gap_margin = csc_margin;
  cfg.csc_n_actions = 8;
  cfg.usc_n_actions = 8;
  cfg.usc_penalty_sign = term == Term::UscFlipped ? -1.0 : 1.0;
  Mlp q({O + M, 32, 32, 1}, Head::Linear);
  q.init(rng, 0.3f);
  const Eigen::MatrixXf S = test::random_matrix(rng, O, B);
  const Eigen::MatrixXf A = Eigen::MatrixXf::Constant(M, B, 0.8f) + test::random_matrix(rng, M, B, 0.05);
  MlpWork w;
  q.prepare(w, B);
  w.input() << S, A;
  q.forward(w);
  const Eigen::RowVectorXf y = w.output().row(0);   // TD error zero at the start
  CscLoss csc;
  UscLoss usc;
  csc.prepare(q, cfg, B);
  usc.prepare(q, cfg, B);
  Adam opt;
  opt.init(q.num_params(), 1e-3f);
  const double before = ood_gap(q, S, A);
  UpdateStats st;
  for (int it = 0; it < steps; ++it) {
    q.prepare(w, B);
    w.input() << S, A;
    q.zero_grads();
    switch (term) {
      case Term::TdOnly: td_loss(q, w, y, true); break;
      case Term::Csc: csc.draw_actions(rng, nullptr); csc.evaluate(q, w, S, y, true, st); break;
      default: usc.draw_actions(rng); usc.evaluate(q, w, S, y, true, st); break;
    }
    opt.step(q.params(), q.grads());
  }
  return ood_gap(q, S, A) - (absolute ? 0.0 : before);
}

TEST(Directions, CscRaisesOodCostRelativeToData) {
  const double td = gap_change(Term::TdOnly), csc = gap_change(Term::Csc);
  EXPECT_GT(csc, 0.05);
  EXPECT_GT(csc, td + 0.05);
}

TEST(Directions, CscHingeBoundsTheGapWhereThePlainTermKeepsGrowing) {
  // Without the hinge nothing stops the OOD push (on CarGoal1 the gap reached -144 in 1000 updates).
  const double plain = gap_change(Term::Csc, 0.0, 300, true), hinged = gap_change(Term::Csc, 0.3, 300, true);
  RecordProperty("gap_plain", std::to_string(plain));
  RecordProperty("gap_hinged", std::to_string(hinged));
  // Measured: plain 93, hinged 0.57 (the soft maximum over each step's own random actions is held near
  // data + margin; fresh actions, generalisation across states and Adam's momentum add a little).
  EXPECT_GT(plain, 10.0);
  EXPECT_GT(plain, 20.0 * hinged);
  EXPECT_LT(hinged, 1.0);
  EXPECT_GT(hinged, 0.1);
}

TEST(Directions, UscTermMovesTheWayItsSignSays) {
  const double td = gap_change(Term::TdOnly);
  const double written = gap_change(Term::UscWritten), flipped = gap_change(Term::UscFlipped);
  // As written (+1): minimising lse z(s, a') - z(s, a) lowers Q_C at random actions vs data actions.
  EXPECT_LT(written, td - 0.01);
  // Flipped (-1): the conservative (CSC) direction.
  EXPECT_GT(flipped, td + 0.01);
  RecordProperty("gap_change_td", std::to_string(td));
  RecordProperty("gap_change_usc_written", std::to_string(written));
  RecordProperty("gap_change_usc_flipped", std::to_string(flipped));
}

TEST(Refinement, MovesUncertainSamplesTowardConfidentNeighboursWithinTheTrustRegion) {
  Rng rng(8);
  AgentConfig cfg;
  cfg.obs_dim = O;
  cfg.act_dim = M;
  cfg.usc_refine_n = 8;
  cfg.usc_refine_rho = 1e-2;
  cfg.usc_refine_lr = 3e-3;
  Mlp q({O + M, 32, 32, 1}, Head::Linear);
  q.init(rng, 0.5f);
  const Eigen::MatrixXf X = test::random_matrix(rng, O + M, B);
  Eigen::VectorXf u = test::random_matrix(rng, B, 1).cwiseAbs();
  RunningStats stats;
  stats.init(O);
  for (int i = 0; i < B; ++i) {
    Eigen::VectorXf s = X.col(i).head(O);
    stats.add(s.data());
  }
  Refiner ref;
  ref.prepare(q, cfg, B);
  Adam opt;
  opt.init(q.num_params(), static_cast<float>(cfg.usc_refine_lr));
  UpdateStats st;
  ref.run(q, opt, X, u, stats, st);
  EXPECT_EQ(st.refined, 8);
  EXPECT_LT(st.refine_gap_after, st.refine_gap_before);
  EXPECT_LE(st.refine_deviation, ref.rho_used());
  // The refined set is the top-8 by u.
  std::vector<int> idx(B);
  for (int i = 0; i < B; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return u(a) > u(b); });
  std::vector<int> top(idx.begin(), idx.begin() + 8), got = ref.refined();
  std::sort(top.begin(), top.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(top, got);

  // An impossible trust region (rho = 0) leaves the critic as it was.
  cfg.usc_refine_rho = 0.0;
  Refiner strict;
  strict.prepare(q, cfg, B);
  const Eigen::VectorXf before = q.params();
  strict.run(q, opt, X, u, stats, st);
  EXPECT_EQ(st.refined, 0);
  EXPECT_EQ((q.params() - before).norm(), 0.0f);
}

}  // namespace
}  // namespace usc
