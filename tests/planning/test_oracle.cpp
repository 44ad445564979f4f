// The oracle reaches goals at zero cost on open levels, does not brush vases when it turns in place, and
// its act() allocates nothing after warm-up.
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

TEST(Oracle, TurnsInPlaceLeaveTheVasesAlone) {
  // Five CarGoal2 episodes of `usc eval` (seed 0: episodes 3, 8, 18, 48, 61) in which the turn in place
  // pushed a vase (7 to 50 costly steps each) while the tracker looked only 6 cm back or ahead for room.
  CarEnv env(load_builtin_scenario("CarGoal2"), "CarGoal2");
  OraclePolicy oracle(env);
  std::vector<OracleEpisode> eps;
  run_oracle_episodes(env, oracle, {3111041202038933197ull, 3691546119705454350ull, 7162200158197848806ull,
                                    6619940298454477165ull, 7428287737046854951ull}, eps);
  int vase_steps = 0, goals = 0;
  for (const auto& e : eps) {
    vase_steps += e.other_steps;  // cost_vases_contact and cost_vases_velocity
    goals += e.goals;
  }
  EXPECT_LE(vase_steps, 2);
  EXPECT_GE(goals, 5 * 6);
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
