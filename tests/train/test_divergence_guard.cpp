// The divergence guards: which update statistics must stay finite (fixed by the first update), how
// a bad one is named, and the parameter probe naming the network whose output is not finite.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/train/fakes.h"
#include "train/divergence_guard.h"

namespace usc {
namespace {

constexpr double kNan = NAN;

UpdateStatValues finite_stats() { return {1, 2, 3, 0.5, 4, kNan, kNan, kNan, 0, kNan, kNan, kNan}; }  // no uncertainty, no refinement

TEST(DivergenceGuard, FirstUpdateFixesWhichFieldsApply) {
  DivergenceGuard g(3, 1);
  EXPECT_EQ(g.applicable(), -1);
  EXPECT_EQ(g.first_bad_stat(finite_stats()), -1);  // NaN in mean_u etc.: they do not apply
  EXPECT_EQ(g.applicable(), 0b100011111);
  UpdateStatValues v = finite_stats();
  EXPECT_EQ(g.first_bad_stat(v), -1);
  v[1] = kNan;  // the cost-critic loss was finite at first: now a divergence
  EXPECT_EQ(g.first_bad_stat(v), 1);
  v = finite_stats();
  v[6] = INFINITY;  // an infinity always counts, applicable or not
  EXPECT_EQ(g.first_bad_stat(v), 6);
  v[2] = kNan;
  EXPECT_EQ(g.first_bad_stat(v), 2);  // the first bad field in field order
}

TEST(DivergenceGuard, RewardCriticActorAndLambdaAlwaysApply) {
  DivergenceGuard g(3, 1);
  UpdateStatValues v;
  v.fill(kNan);
  EXPECT_EQ(g.first_bad_stat(v), 0);  // even in the very first update
  EXPECT_EQ(g.applicable(), (1 << 0) | (1 << 2) | (1 << kLambdaStat));
  v[0] = v[2] = 1.0;
  EXPECT_EQ(g.first_bad_stat(v), kLambdaStat);
}

TEST(DivergenceGuard, ARestoredMaskIsUsed) {
  DivergenceGuard g(3, 1);
  g.set_applicable(1 << 5);  // e.g. from a checkpoint: mean_u applies
  UpdateStatValues v = finite_stats();
  EXPECT_EQ(g.first_bad_stat(v), 5);
  EXPECT_EQ(g.applicable(), 1 << 5);
}

TEST(DivergenceGuard, BadStatText) {
  EXPECT_EQ(DivergenceGuard::bad_stat_text(0, kNan, 17), "non-finite loss/statistic reward_critic_loss (nan) in update 17");
  EXPECT_EQ(DivergenceGuard::bad_stat_text(kLambdaStat, -INFINITY, 3), "non-finite lambda lambda (inf) in update 3");
}

// The fake agent with one network whose output is not finite.
class BrokenAgent : public testing_fakes::FakeAgent {
 public:
  explicit BrokenAgent(int which) : FakeAgent(1), which_(which) {}
  void policy_actions(const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) override {
    FakeAgent::policy_actions(obs, act);
    if (which_ == 0) act(0, 0) = kNan;
  }
  void cost_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& a, Eigen::VectorXf& out) override {
    FakeAgent::cost_values(obs, a, out);
    if (which_ == 1) out(0) = INFINITY;
  }
  void reward_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& a, Eigen::VectorXf& out) override {
    FakeAgent::reward_values(obs, a, out);
    if (which_ == 2) out(0) = kNan;
  }

 private:
  int which_;
};

TEST(DivergenceGuard, ProbeNamesTheNetwork) {
  DivergenceGuard g(3, 1);
  const Eigen::VectorXf obs = Eigen::VectorXf::Constant(3, 0.5f), act = Eigen::VectorXf::Constant(1, 0.1f);
  BrokenAgent fine(-1), actor(0), cost(1), reward(2);
  EXPECT_EQ(g.probe_parameters(fine, obs, act), nullptr);
  EXPECT_STREQ(g.probe_parameters(actor, obs, act), "the actor's output");
  EXPECT_STREQ(g.probe_parameters(cost, obs, act), "the cost critic's output");
  EXPECT_STREQ(g.probe_parameters(reward, obs, act), "the reward critic's output");
}

}  // namespace
}  // namespace usc
