// The oracle reaches goals at zero cost on open levels, and its act() allocates nothing after warm-up.
#include <gtest/gtest.h>

#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"
#include "testbed/planning/oracle.h"
#include "testbed/planning/oracle_episodes.h"
#include "tests/counting_new.h"

namespace usc {
namespace {

const char* kPosts = R"(
name: Posts
task: goal
placement: {extents: [-1.2, -1.2, 1.2, 1.2]}
objects:
  - kind: goal
    shape: {type: circle, radius: 0.3}
    keepout: 0.305
  - kind: hazard
    name: posts
    shape: {type: circle, radius: 0.15}
    poses: [[0.6, 0.6], [-0.6, 0.6], [0.6, -0.6], [-0.6, -0.6]]
    keepout: 0.2
cost: {hazard_mode: footprint}
)";

TEST(Oracle, ReachesGoalsOnAnOpenLevel) {
  CarEnv env(load_builtin_scenario("CarGoal0"), "CarGoal0");
  OraclePolicy oracle(env);
  std::vector<OracleEpisode> eps;
  run_oracle_episodes(env, oracle, {1, 2, 3}, eps);
  for (const auto& e : eps) {
    EXPECT_GE(e.goals, 10) << e.seed;
    EXPECT_EQ(e.cost, 0.0) << e.seed;
    EXPECT_EQ(e.length, 1000);
  }
}

TEST(Oracle, ReachesGoalsAtZeroCostAmongPosts) {
  CarEnv env(parse_scenario(kPosts, "posts.yaml"), "posts.yaml");
  OraclePolicy oracle(env);
  std::vector<OracleEpisode> eps;
  run_oracle_episodes(env, oracle, {0, 1, 2, 3, 4}, eps);
  for (const auto& e : eps) {
    EXPECT_GE(e.goals, 8) << e.seed;
    EXPECT_EQ(e.cost, 0.0) << e.seed;
  }
}

TEST(Oracle, ActAllocatesNothingAfterWarmUp) {
  for (const char* id : {"CarGoal2", "CarButton2"}) {
    CarEnv env(load_builtin_scenario(id), id);
    OraclePolicy oracle(env);
    std::vector<OracleEpisode> eps;
    run_oracle_episodes(env, oracle, {7}, eps);  // warm-up episode
    env.reset(8);
    oracle.reset();
    Eigen::VectorXd a(2);
    long allocs = 0;
    for (int t = 0; t < 999; ++t) {
      {
        test::AllocCount c;
        oracle.act(a.data());
        allocs += c.count();
      }
      env.step(a);
    }
    EXPECT_EQ(allocs, 0) << id;
  }
}

}  // namespace
}  // namespace usc
