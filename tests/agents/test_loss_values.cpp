// The CSC and USC cost-critic loss values (and the statistics they report) against literal
// double-precision re-implementations of their formulas (cost_losses.h), on small batches, with the
// networks evaluated by the independent double MLP (double_reference.h). Also the OOD action draws:
// uniform in [-1, 1], or clip(pi(s) + sigma xi), replayed from the same seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "agents/cost_losses.h"
#include "tests/agents/double_reference.h"

namespace usc {
namespace {

constexpr int O = 4, A = 2, B = 24;

struct Batch {
  Rng rng{31};
  AgentConfig cfg;
  Mlp q{{O + A, 16, 12, 1}, Head::Linear};
  MlpWork w;
  Eigen::MatrixXf X, S;
  Eigen::RowVectorXf y;
  Batch() {
    cfg.obs_dim = O;
    cfg.act_dim = A;
    q.init(rng, 2.0f);   // a wide spread of Q: z-scores of order 1, both sides of the mean
    q.prepare(w, B);
    const ref::DoubleMlp d(q);
    X.resize(O + A, B);
    for (int j = 0; j < B; ++j) {
      do {   // actions in [-1, 1]; every sample away from the ReLU kinks (its gradient enters u)
        for (int i = 0; i < O + A; ++i) X(i, j) = static_cast<float>(i < O ? rng.normal() : rng.uniform(-1.0, 1.0));
      } while (d.kink_margin(X.col(j).cast<double>()) < 1e-4);
    }
    S = X.topRows(O);
    y.resize(B);   // TD targets near Q: the conservative term is not drowned by the TD term
    for (int i = 0; i < B; ++i) y(i) = static_cast<float>(d.output(X.col(i).cast<double>()) + 0.2 * rng.normal());
  }
};

// Q at column c of the pass: (s_i, a'_ij) with c = j * n_states + i.
double pass_q(const ref::DoubleMlp& d, const Eigen::MatrixXf& S, const Eigen::MatrixXf& acts, int i, int j,
              int n_states) {
  Eigen::VectorXd x(O + A);
  x.head(O) = S.col(i).cast<double>();
  x.tail(A) = acts.col(j * n_states + i).cast<double>();
  return d.output(x);
}

double td_reference(const std::vector<double>& Q, const Eigen::RowVectorXf& y) {
  double s = 0.0;
  for (size_t i = 0; i < Q.size(); ++i) s += (Q[i] - y(i)) * (Q[i] - y(i));
  return 0.5 * s / static_cast<double>(Q.size());
}

// ---------------------------------------------------------------------------------------------- CSC

struct CscCase {
  double margin;   // <= 0: no hinge
  double temperature;
};

TEST(LossValues, CscMatchesItsFormula) {
  for (const CscCase c : {CscCase{0.0, 1.0}, CscCase{0.0, 0.4}, CscCase{0.05, 0.5}}) {
    SCOPED_TRACE("margin " + std::to_string(c.margin) + ", T " + std::to_string(c.temperature));
    Batch b;
    b.cfg.csc_alpha = 0.7;
    b.cfg.csc_n_actions = 5;
    b.cfg.csc_temperature = c.temperature;
    b.cfg.csc_gap_margin = c.margin;
    CscLoss loss;
    loss.prepare(b.q, b.cfg, B);
    loss.draw_actions(b.rng, nullptr);
    const Eigen::MatrixXf acts = loss.pass().actions();
    b.w.input() = b.X;
    UpdateStats st;
    const double got = loss.evaluate(b.q, b.w, b.S, b.y, false, st);

    const ref::DoubleMlp d(b.q);
    const int N = b.cfg.csc_n_actions;
    const double T = c.temperature;
    std::vector<double> Q(B);
    double gap = 0.0, term = 0.0;
    int hinged = 0;
    for (int i = 0; i < B; ++i) {
      Q[i] = d.output(b.X.col(i).cast<double>());
      double mean_exp = 0.0;
      for (int j = 0; j < N; ++j) mean_exp += std::exp(pass_q(d, b.S, acts, i, j, B) / T) / N;
      const double g = Q[i] - T * std::log(mean_exp);   // Q(s, a) - T log mean_j exp(Q(s, a'_j) / T)
      gap += g / B;
      term += (c.margin > 0.0 ? std::max(-c.margin, g) : g) / B;
      hinged += c.margin > 0.0 && g < -c.margin;
    }
    if (c.margin > 0.0) {
      ASSERT_GT(hinged, 0) << "the hinge must cut some samples for the case to test it";
    }
    const double want = td_reference(Q, b.y) + b.cfg.csc_alpha * term;
    EXPECT_NEAR(got, want, 1e-5 * (1.0 + std::abs(want)));
    EXPECT_NEAR(st.penalty_term, gap, 1e-5 * (1.0 + std::abs(gap)));
    double mean_q = 0.0;
    for (double v : Q) mean_q += v / B;
    EXPECT_NEAR(st.mean_q_cost, mean_q, 1e-5 * (1.0 + std::abs(mean_q)));
  }
}

TEST(LossValues, CscOodActionsAreUniformOrPolicyPlusNoiseClipped) {
  Batch b;
  b.cfg.csc_n_actions = 3;
  CscLoss uniform;
  uniform.prepare(b.q, b.cfg, B);
  Rng r1(5), replay1(5);
  uniform.draw_actions(r1, nullptr);
  const Eigen::MatrixXf au = uniform.pass().actions();
  for (int c = 0; c < au.cols(); ++c)
    for (int d = 0; d < A; ++d) ASSERT_EQ(au(d, c), static_cast<float>(replay1.uniform(-1.0, 1.0))) << c;

  b.cfg.csc_ood = "policy";
  b.cfg.csc_ood_sigma = 0.6;   // large enough that some draws are clipped
  CscLoss policy;
  policy.prepare(b.q, b.cfg, B);
  Eigen::MatrixXf pi(A, B);
  for (int i = 0; i < B; ++i) pi.col(i) << 0.9f * std::sin(0.3f * i), -0.8f;
  Rng r2(6), replay2(6);
  policy.draw_actions(r2, &pi);
  const Eigen::MatrixXf ap = policy.pass().actions();
  int clipped = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < B; ++i)
      for (int d = 0; d < A; ++d) {
        const double v = pi(d, i) + 0.6 * replay2.normal();
        clipped += std::abs(v) > 1.0;
        ASSERT_EQ(ap(d, j * B + i), static_cast<float>(std::clamp(v, -1.0, 1.0))) << i << " " << j << " " << d;
      }
  EXPECT_GT(clipped, 0);
}

// ---------------------------------------------------------------------------------------------- USC

struct UscCase {
  int penalty_batch;   // 0 = all B
  double sign;
  bool log_mean_exp;
  double margin;
};

class UscLossValue : public ::testing::TestWithParam<UscCase> {};

TEST_P(UscLossValue, MatchesItsFormula) {
  const UscCase c = GetParam();
  Batch b;
  b.cfg.usc_penalty_batch = c.penalty_batch;
  b.cfg.usc_penalty_sign = c.sign;
  b.cfg.usc_log_mean_exp = c.log_mean_exp;
  b.cfg.usc_penalty_margin = c.margin;
  b.cfg.usc_n_actions = 5;
  b.cfg.usc_kappa = 0.05;    // scores well inside (0, 1)
  b.cfg.usc_z_eps = 0.01;    // large enough that dropping it would show
  UscLoss loss;
  loss.prepare(b.q, b.cfg, B);
  const int P = loss.pool();
  ASSERT_EQ(P, c.penalty_batch == 0 ? B : c.penalty_batch);
  loss.draw_actions(b.rng);
  const Eigen::MatrixXf acts = loss.pass().actions();
  b.w.input() = b.X;
  UpdateStats st;
  const double got = loss.evaluate(b.q, b.w, b.S, b.y, false, st);

  // The reference, term by term.
  const ref::DoubleMlp d(b.q);
  const int N = b.cfg.usc_n_actions;
  std::vector<double> Q(B);
  double mu = 0.0;
  for (int i = 0; i < B; ++i) mu += (Q[i] = d.output(b.X.col(i).cast<double>())) / B;
  double var = 0.0;
  for (double v : Q) var += (v - mu) * (v - mu) / B;
  const double sigma = std::sqrt(var), scale = 1.0 / (sigma + b.cfg.usc_z_eps);
  const ref::ExplicitInfluence infl(d, b.X.leftCols(P), b.cfg.usc_kappa);
  double penalty = 0.0, mean_u = 0.0;
  int above = 0, hinged = 0;
  for (int i = 0; i < P; ++i) {
    const double u = infl.in_reference(i);
    mean_u += u / P;
    const double weight = std::log1p(u) * (Q[i] > mu ? 2.0 : 1.0);   // log(1 + u) (1 + 1{Q > mu})
    above += Q[i] > mu;
    double sum_exp = 0.0;
    for (int j = 0; j < N; ++j) sum_exp += std::exp((pass_q(d, b.S, acts, i, j, P) - mu) * scale);
    double term = std::log(sum_exp) - (c.log_mean_exp ? std::log(static_cast<double>(N)) : 0.0) - (Q[i] - mu) * scale;
    if (c.margin > 0.0) {
      hinged += c.sign * term < -c.margin;
      term = c.sign * std::max(c.sign * term, -c.margin);
    }
    penalty += 0.5 * weight * term / P;
  }
  ASSERT_GT(above, 0);
  ASSERT_LT(above, P);
  if (c.margin > 0.0) {
    ASSERT_GT(hinged, 0) << "the hinge must cut some samples for the case to test it";
  }

  const Eigen::VectorXf& u = loss.detached().u;
  ASSERT_EQ(u.size(), P);
  for (int i = 0; i < P; ++i) EXPECT_NEAR(u(i), infl.in_reference(i), 1e-4) << "u of sample " << i;
  EXPECT_NEAR(loss.detached().mu, mu, 1e-5 * (1 + std::abs(mu)));
  EXPECT_NEAR(loss.detached().sigma, sigma, 1e-5 * (1 + sigma));
  EXPECT_NEAR(st.mean_u, mean_u, 1e-4);
  EXPECT_NEAR(st.penalty_term, penalty, 2e-4 * (1e-2 + std::abs(penalty)));
  const double want = td_reference(Q, b.y) + c.sign * penalty;
  EXPECT_NEAR(got, want, 2e-4 * (1e-2 + std::abs(want)));
  EXPECT_GT(std::abs(penalty), 0.05 * td_reference(Q, b.y)) << "the penalty must weigh in the total";
}

std::string usc_case_name(const UscCase& c) {
  return std::string(c.penalty_batch == 0 ? "WholeBatch" : "SubBatch") + (c.sign > 0 ? "Written" : "Flipped") +
         (c.log_mean_exp ? "LogMeanExp" : "") + (c.margin > 0.0 ? "Hinged" : "");
}
void PrintTo(const UscCase& c, std::ostream* os) { *os << usc_case_name(c); }

INSTANTIATE_TEST_SUITE_P(Variants, UscLossValue,
                         ::testing::Values(UscCase{0, 1.0, false, 0.0}, UscCase{16, 1.0, false, 0.0},
                                           UscCase{16, -1.0, true, 0.0}, UscCase{0, 1.0, true, 0.0},
                                           UscCase{16, 1.0, true, 0.1}, UscCase{0, -1.0, false, 0.3}),
                         [](const ::testing::TestParamInfo<UscCase>& p) { return usc_case_name(p.param); });

}  // namespace
}  // namespace usc
