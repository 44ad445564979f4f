// GramInfluence against an independent reference: per-sample gradients G (M x P) from a double
// backprop written from the formulas, K = G G^T and a double M x M solve. Pool sizes 24 (one block),
// 64 (one halving of the recursive triangular inverse), 97 (uneven halves) and 256 (three levels),
// for both heads, for the in-reference scores and the query form.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "agents/nn/influence.h"
#include "tests/agents/double_reference.h"

namespace usc {
namespace {

constexpr int kIn = 6;

// Unit-upstream workspace (output_grad = 1, then backprop) over the columns of x.
void unit_backprop(const Mlp& net, MlpWork& w, const Eigen::MatrixXf& x) {
  net.prepare(w, static_cast<int>(x.cols()));
  w.input() = x;
  net.forward(w);
  w.output_grad().setOnes();
  net.backprop(w, false);
}

struct Case {
  int m;
  Head head;
};

class InfluenceReference : public ::testing::TestWithParam<Case> {};

TEST_P(InfluenceReference, ScoresMatchExplicitGradientsAndADoubleSolve) {
  const Case c = GetParam();
  Rng rng(100 + c.m);
  Mlp net({kIn, 32, 32, 1}, c.head);   // P = 1313 > M: K has full rank
  net.init(rng, 0.7f);
  const ref::DoubleMlp dnet(net);
  const Eigen::MatrixXf X = ref::inputs_away_from_kinks(dnet, rng, kIn, c.m, 1.0);
  const Eigen::MatrixXf Xq = ref::inputs_away_from_kinks(dnet, rng, kIn, 9, 2.5);   // some far outside
  MlpWork rw, qw;
  unit_backprop(net, rw, X);
  unit_backprop(net, qw, Xq);
  for (double kappa : {0.1, 1.0}) {
    SCOPED_TRACE("M = " + std::to_string(c.m) + ", kappa = " + std::to_string(kappa));
    const ref::ExplicitInfluence brute(dnet, X, kappa);
    GramInfluence inf;
    inf.build(net, rw, c.m, kappa);
    const Eigen::MatrixXd K = inf.gram().cast<double>();
    EXPECT_LT((K - brute.K).norm() / brute.K.norm(), 1e-5);
    EXPECT_NEAR(inf.delta() / brute.delta, 1.0, 1e-5);

    Eigen::VectorXf u;
    inf.in_reference(u);
    ASSERT_EQ(u.size(), c.m);
    double worst = 0.0, spread_lo = 1.0, spread_hi = 0.0;
    for (int i = 0; i < c.m; ++i) {
      const double b = brute.in_reference(i);
      worst = std::max(worst, std::abs(u(i) - b));
      spread_lo = std::min(spread_lo, b);
      spread_hi = std::max(spread_hi, b);
    }
    // Float factorisation of a matrix with cond <= 1 + M / kappa: measured at most 3e-6 (M = 256).
    EXPECT_LT(worst, 1e-4) << "largest |u - u_ref| over the reference members";
    EXPECT_GT(spread_hi - spread_lo, 0.05) << "the scores must differ for the comparison to mean anything";

    inf.query(net, rw, qw, static_cast<int>(Xq.cols()), u);
    for (int j = 0; j < Xq.cols(); ++j) {
      const double b = brute.query(dnet, Xq.col(j));
      EXPECT_NEAR(u(j), b, 2e-4 * std::max(1.0, b)) << "query " << j;   // measured 1e-5
    }
  }
}

std::string case_name(const Case& c) { return "M" + std::to_string(c.m) + (c.head == Head::Tanh ? "Tanh" : "Linear"); }
std::string name(const ::testing::TestParamInfo<Case>& p) { return case_name(p.param); }
void PrintTo(const Case& c, std::ostream* os) { *os << case_name(c); }

INSTANTIATE_TEST_SUITE_P(Pools, InfluenceReference,
                         ::testing::Values(Case{24, Head::Linear}, Case{24, Head::Tanh}, Case{64, Head::Linear},
                                           Case{64, Head::Tanh}, Case{97, Head::Linear}, Case{256, Head::Linear},
                                           Case{256, Head::Tanh}),
                         name);

}  // namespace
}  // namespace usc
