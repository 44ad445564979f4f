// Env steps allocate nothing after warm-up (DESIGN.md: hot paths allocate nothing), counted with
// replacement global allocators that are active for this test program only.
#include <gtest/gtest.h>

#include "common/rng.h"
#include "tests/counting_new.h"
#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/mujoco/half_cheetah_env.h"

namespace usc {
namespace {

// Runs `steps` env steps (resetting at episode ends) and returns the allocations they made.
template <class E>
long allocations_while_stepping(E& env, int steps) {
  Rng rng(3);
  Eigen::VectorXd a(env.spec().action_space.size());
  env.reset(0);
  for (int warm = 0; warm < 60; ++warm) {   // warm-up: one full FetchReach episode and more
    for (int i = 0; i < a.size(); ++i) a[i] = rng.uniform(-1.0, 1.0);
    if (const StepResult& r = env.step(a); r.truncated || r.terminated) env.reset();
  }
  test::AllocCount c;
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < a.size(); ++i) a[i] = rng.uniform(-1.0, 1.0);
    const StepResult& r = env.step(a);
    if (r.truncated || r.terminated) env.reset();
  }
  return c.count();
}

TEST(NoAlloc, HalfCheetahStep) {
  HalfCheetahEnv env;
  EXPECT_EQ(allocations_while_stepping(env, 300), 0);
}

TEST(NoAlloc, FetchReachStepIncludingHazardQueries) {
  // A fixed hazard around the start makes sure the inside branch of the FCL query runs too.
  FetchReachEnv probe;
  FetchReachOptions o;
  o.hazards.placement = FetchHazardOptions::Placement::Fixed;
  o.hazards.fixed = {SphereHazard{probe.initial_grip(), 0.1}};
  FetchReachEnv env(o);
  EXPECT_EQ(allocations_while_stepping(env, 150), 0);
  FetchReachEnv dflt;
  EXPECT_EQ(allocations_while_stepping(dflt, 150), 0);
}

}  // namespace
}  // namespace usc
