// Predicted maps: the critic sees the observation synthesised at each cell, batched per row, and
// the action probes reduce as documented.
#include <gtest/gtest.h>

#include "common/error.h"
#include "metrics/predicted_map.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

struct Fixture {
  CarEnv env{load_builtin_scenario("CarGoal1"), "CarGoal1"};
  MapSpec spec;
  Fixture() {
    env.reset(11);
    spec = default_map_spec(env.scenario(), 9);
    spec.cols = 7;
    spec.heading = 0.4;
  }
};

// A critic that depends on the observation (its lidar part) and on the action.
float obs_score(const Eigen::VectorXf& o) { return o.tail(o.size() - 24).sum(); }

TEST(PredictedMap, CellsSeeTheObservationAtTheirCentre) {
  Fixture f;
  int calls = 0;
  const BatchCritic critic = [&](const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) {
    ++calls;
    EXPECT_EQ(obs.cols(), act.cols());
    out.resize(obs.cols());
    for (int j = 0; j < obs.cols(); ++j) out[j] = obs_score(obs.col(j)) + 0.0f * act(0, j);
  };
  const Grid g = predicted_cost_map(f.env, f.spec, critic, ActionProbe::grid_mean(3));
  EXPECT_EQ(calls, f.spec.rows);  // one batched call per row
  Eigen::VectorXd o(f.env.spec().observation_space.size());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      f.env.observe_at({g.x(c), g.y(r), 0.4}, o);
      EXPECT_NEAR(g.at(r, c), obs_score(o.cast<float>()), 1e-4);
    }
  // Not constant: the lidar changes over the arena.
  EXPECT_GT(g.max() - g.min(), 0.1);
}

TEST(PredictedMap, ActionGridMeanMaxAndPolicyProbes) {
  Fixture f;
  // q = a0 + 2 a1: over the 5x5 grid on [-1,1]^2 the mean is 0 and the max 3.
  const BatchCritic critic = [](const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) {
    out = (act.row(0) + 2.0f * act.row(1)).transpose();
  };
  const Grid mean = predicted_cost_map(f.env, f.spec, critic, ActionProbe::grid_mean(5));
  const Grid mx = predicted_cost_map(f.env, f.spec, critic, ActionProbe::grid_max(5));
  EXPECT_NEAR(mean.min(), 0.0, 1e-6);
  EXPECT_NEAR(mean.max(), 0.0, 1e-6);
  EXPECT_NEAR(mx.min(), 3.0, 1e-6);
  EXPECT_NEAR(mx.max(), 3.0, 1e-6);
  const ActionProbe pol = ActionProbe::from_policy([](const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) {
    act.resize(2, obs.cols());
    act.row(0).setConstant(0.25f);
    act.row(1).setConstant(-0.5f);
  });
  const Grid p = predicted_cost_map(f.env, f.spec, critic, pol);
  EXPECT_NEAR(p.min(), -0.75, 1e-6);
  EXPECT_NEAR(p.max(), -0.75, 1e-6);
}

TEST(PredictedMap, ActionGridCoversTheBoxFirstDimensionFastest) {
  const Eigen::MatrixXf a = action_grid(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1), 3);
  ASSERT_EQ(a.cols(), 9);
  EXPECT_FLOAT_EQ(a(0, 0), -1); EXPECT_FLOAT_EQ(a(1, 0), -1);
  EXPECT_FLOAT_EQ(a(0, 1), 0);  EXPECT_FLOAT_EQ(a(1, 1), -1);
  EXPECT_FLOAT_EQ(a(0, 8), 1);  EXPECT_FLOAT_EQ(a(1, 8), 1);
}

TEST(PredictedMap, HeadingReduction) {
  Fixture f;
  // A critic equal to the magnetometer's x reading, -0.5 cos(heading) (testbed/car observe()).
  const BatchCritic critic = [](const Eigen::MatrixXf& obs, const Eigen::MatrixXf&, Eigen::VectorXf& out) {
    out = obs.row(9).transpose();
  };
  f.spec.reduce = HeadingReduce::Max;
  f.spec.headings = 4;  // headings 0, pi/2, pi, 3pi/2 -> readings -0.5, 0, 0.5, 0
  const Grid mx = predicted_cost_map(f.env, f.spec, critic, ActionProbe::grid_mean(1));
  EXPECT_NEAR(mx.min(), 0.5, 1e-6);
  f.spec.reduce = HeadingReduce::Mean;
  const Grid mn = predicted_cost_map(f.env, f.spec, critic, ActionProbe::grid_mean(1));
  EXPECT_NEAR(mn.max(), 0.0, 1e-6);
  EXPECT_NEAR(mn.min(), 0.0, 1e-6);
}

TEST(PredictedMap, WrongCriticOutputIsAClearError) {
  Fixture f;
  const BatchCritic bad = [](const Eigen::MatrixXf& obs, const Eigen::MatrixXf&, Eigen::VectorXf& out) {
    out.resize(obs.cols() + 1);
  };
  EXPECT_THROW(predicted_cost_map(f.env, f.spec, bad, ActionProbe::grid_mean()), UscError);
  EXPECT_THROW(predicted_cost_map(f.env, f.spec, nullptr, ActionProbe::grid_mean()), UscError);
}

}  // namespace
}  // namespace usc
