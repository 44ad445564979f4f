// Hot paths allocate nothing after warm-up: a car env step and a vector-env step with autoreset.
#include <gtest/gtest.h>

#include "common/rng.h"
#include "tests/counting_new.h"
#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/registry.h"
#include "testbed/core/vector_env.h"

namespace usc {
namespace {

// Allocations made by `steps` random steps of one episode (resets rebuild the world and may allocate).
long allocations_in_steps(Env& env, int warm, int steps) {
  Rng rng(5);
  Eigen::VectorXd a(env.spec().action_space.size());
  env.reset(1);
  for (int t = 0; t < warm; ++t) {
    for (int i = 0; i < a.size(); ++i) a[i] = rng.uniform(-1.0, 1.0);
    env.step(a);
  }
  test::AllocCount c;
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < a.size(); ++i) a[i] = rng.uniform(-1.0, 1.0);
    env.step(a);
  }
  return c.count();
}

TEST(NoAlloc, CarEnvStepsAllocateNothing) {
  for (const char* id : {"CarGoal1", "CarGoal2", "CarButton2"}) {
    auto env = make_env(id);
    EXPECT_EQ(allocations_in_steps(*env, 300, 600), 0) << id;
  }
}

TEST(NoAlloc, VectorEnvStepWithAutoreset) {
  VectorEnv venv(2, [](int) { return std::make_unique<FetchReachEnv>(); }, 2, AutoReset::SameStep);
  venv.reset(1);
  const Eigen::MatrixXd actions = Eigen::MatrixXd::Constant(4, 2, 0.3);
  for (int t = 0; t < 60; ++t) venv.step(actions);   // warm-up, one autoreset each
  test::AllocCount c;
  for (int t = 0; t < 60; ++t) venv.step(actions);   // another autoreset each
  EXPECT_EQ(c.count(), 0);
}

}  // namespace
}  // namespace usc
