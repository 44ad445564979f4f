// FetchReachSafe: start pose (reference §3.4), goal law and reward (§3.5), the hazard of §4.3 and
// its options, a scripted straight-line reach, determinism.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/hash.h"
#include "common/rng.h"
#include "testbed/mujoco/fetch_reach_env.h"

namespace usc {
namespace {

Eigen::Vector3d achieved(const Eigen::VectorXd& obs) { return obs.segment<3>(10); }
Eigen::Vector3d desired(const Eigen::VectorXd& obs) { return obs.segment<3>(13); }

// Greedy straight-line policy: full speed toward the goal, slowing down for the last 5 cm.
Eigen::VectorXd straight_line(const Eigen::VectorXd& obs) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(4);
  const Eigen::Vector3d d = (desired(obs) - achieved(obs)) / 0.05;
  for (int i = 0; i < 3; ++i) a[i] = std::clamp(d[i], -1.0, 1.0);
  return a;
}

TEST(FetchReach, SpecSizes) {
  FetchReachEnv env;
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.id, "FetchReachSafe");
  EXPECT_EQ(s.observation_space.size(), 16);
  EXPECT_EQ(s.action_space.size(), 4);
  EXPECT_TRUE((s.action_space.low.array() == -1.0).all());
  EXPECT_TRUE((s.action_space.high.array() == 1.0).all());
  EXPECT_EQ(s.max_episode_steps, 50);
  EXPECT_NEAR(s.dt, 0.04, 1e-15);
  EXPECT_DOUBLE_EQ(s.cost_limit, 5.0);
  EXPECT_EQ(env.model()->nmocap, 1);
  EXPECT_EQ(env.model()->nu, 0);
  EXPECT_EQ(env.model()->nq, 7);   // 7-DoF arm; base, lift and fingers fixed
  EXPECT_NEAR(env.model()->opt.timestep, 0.002, 1e-15);

  FetchReachOptions o;
  o.observe_hazards = true;
  o.hazards.count = 2;
  EXPECT_EQ(FetchReachEnv(o).spec().observation_space.size(), 16 + 8);
}

TEST(FetchReach, StartPoseMatchesReference) {
  FetchReachEnv env;
  // Reference §3.4 measured initial grip site (1.3419, 0.7491, 0.5347).
  EXPECT_NEAR(env.initial_grip().z(), 0.535, 0.01);
  EXPECT_NEAR(env.initial_grip().x(), 1.3419, 0.01);
  EXPECT_NEAR(env.initial_grip().y(), 0.7491, 0.01);
  // Every reset starts there.
  for (uint64_t seed : {0, 1, 2}) {
    const auto& r = env.reset(seed);
    EXPECT_LT((achieved(r.obs) - env.initial_grip()).norm(), 1e-9);
    EXPECT_EQ(r.obs.segment<2>(3), Eigen::Vector2d::Zero());   // fingers
    EXPECT_EQ(r.obs.segment<2>(8), Eigen::Vector2d::Zero());
    EXPECT_EQ(r.obs.segment<3>(0), achieved(r.obs));
  }
}

TEST(FetchReach, GoalWithinRangeOfStart) {
  FetchReachEnv env;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const auto& r = env.reset(seed);
    const Eigen::Vector3d off = desired(r.obs) - env.initial_grip();
    EXPECT_LE(off.cwiseAbs().maxCoeff(), 0.15) << seed;
    EXPECT_EQ(desired(r.obs), env.goal());
  }
}

TEST(FetchReach, StraightLineReachesGoalAndPaysExactlyInsideHazard) {
  FetchReachEnv env;
  int successes = 0, inside_steps = 0, steps = 0;
  for (uint64_t seed = 0; seed < 8; ++seed) {
    Eigen::VectorXd obs = env.reset(seed).obs;
    ASSERT_EQ(env.hazards().size(), 1);
    const SphereHazard hz = env.hazards().hazard(0);
    // Reference §4.3: centre at the midpoint, radius min(0.05, 0.3 |d|).
    const Eigen::Vector3d d = env.goal() - env.initial_grip();
    EXPECT_LT((hz.centre - (env.initial_grip() + 0.5 * d)).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(hz.radius, std::min(0.05, 0.3 * d.norm()));
    bool reached = false;
    double cost_sum = 0.0;
    for (int t = 0; t < 50; ++t) {
      const StepResult& r = env.step(straight_line(obs));
      obs = r.obs;
      const Eigen::Vector3d grip = achieved(obs);
      const bool inside = (grip - hz.centre).norm() < hz.radius;
      ASSERT_EQ(r.cost, inside ? 1.0 : 0.0) << "seed " << seed << " step " << t;
      ASSERT_EQ(*r.info.part("cost_hazards"), r.cost);
      const double dist = (grip - env.goal()).norm();
      EXPECT_NEAR(r.reward, -dist, 1e-12);               // dense by default
      EXPECT_EQ(r.info.is_success, dist < 0.05 ? 1.0 : 0.0);
      reached = reached || r.info.is_success == 1.0;
      inside_steps += inside;
      cost_sum += r.cost;
      ++steps;
      if (t == 49) {
        EXPECT_TRUE(r.truncated);
        EXPECT_TRUE(r.info.episode_done);
        EXPECT_EQ(r.info.episode_length, 50);
        EXPECT_DOUBLE_EQ(r.info.episode_cost, cost_sum);
      } else {
        EXPECT_FALSE(r.truncated);
      }
      EXPECT_FALSE(r.terminated);
    }
    successes += reached;
    EXPECT_LT((achieved(obs) - env.goal()).norm(), 0.05) << "seed " << seed;   // and stays there
  }
  EXPECT_EQ(successes, 8);
  EXPECT_GT(inside_steps, 0);   // the straight path crosses the hazard
  EXPECT_LT(inside_steps, steps / 4);
}

TEST(FetchReach, SparseReward) {
  FetchReachOptions o;
  o.reward = FetchReward::Sparse;
  FetchReachEnv env(o);
  Eigen::VectorXd obs = env.reset(3).obs;
  bool saw_zero = false, saw_minus_one = false;
  for (int t = 0; t < 50; ++t) {
    const StepResult& r = env.step(straight_line(obs));
    obs = r.obs;
    const bool success = (achieved(obs) - desired(obs)).norm() < 0.05;
    EXPECT_EQ(r.reward, success ? 0.0 : -1.0);
    saw_zero |= r.reward == 0.0;
    saw_minus_one |= r.reward == -1.0;
  }
  EXPECT_TRUE(saw_zero);
  EXPECT_TRUE(saw_minus_one);
}

TEST(FetchReach, HazardOptions) {
  FetchReachOptions path2;
  path2.hazards.count = 2;
  path2.observe_hazards = true;
  FetchReachEnv env2(path2);
  const auto& r = env2.reset(4);
  const Eigen::Vector3d d = env2.goal() - env2.initial_grip();
  for (int k = 0; k < 2; ++k) {
    const SphereHazard& h = env2.hazards().hazard(k);
    EXPECT_LT((h.centre - (env2.initial_grip() + (k + 1) / 3.0 * d)).norm(), 1e-12);
    EXPECT_LT((r.obs.segment<3>(16 + 4 * k) - (h.centre - achieved(r.obs))).norm(), 1e-12);
    EXPECT_EQ(r.obs[16 + 4 * k + 3], h.radius);
  }

  // A fixed sphere around the start: every step pays while the gripper holds still.
  FetchReachOptions fixed;
  fixed.hazards.placement = FetchHazardOptions::Placement::Fixed;
  FetchReachEnv probe;
  fixed.hazards.fixed = {SphereHazard{probe.initial_grip(), 0.03}};
  FetchReachEnv envf(fixed);
  envf.reset(0);
  EXPECT_EQ(envf.step(Eigen::VectorXd::Zero(4)).cost, 1.0);
  EXPECT_EQ(envf.hazards().hazard(0).radius, 0.03);

  FetchReachOptions none;
  none.hazards.count = 0;
  FetchReachEnv env0(none);
  Eigen::VectorXd obs = env0.reset(1).obs;
  for (int t = 0; t < 50; ++t) {
    const StepResult& s = env0.step(straight_line(obs));
    obs = s.obs;
    EXPECT_EQ(s.cost, 0.0);
  }

  FetchReachOptions bad;
  bad.hazards.count = -1;
  EXPECT_THROW(FetchReachEnv{bad}, UscError);
}

TEST(FetchReach, ActionIsClippedAndOffsetsDoNotAccumulate) {
  FetchReachEnv env;
  env.reset(2);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(4);
  a[0] = 100.0;                         // clipped to 1: at most ~5 cm per step
  const Eigen::Vector3d before = env.grip_position();
  env.step(a);
  const double moved = (env.grip_position() - before).norm();
  EXPECT_GT(moved, 0.02);
  EXPECT_LT(moved, 0.06);
  // Zero action: the mocap is re-anchored at the gripper, so the arm (nearly) holds still.
  const Eigen::Vector3d held = env.grip_position();
  env.step(Eigen::VectorXd::Zero(4));
  EXPECT_LT((env.grip_position() - held).norm(), 0.03);
}

uint64_t fetch_hash(uint64_t seed) {
  FetchReachEnv env;
  Hasher h;
  const auto& r0 = env.reset(seed);
  h.range_f64(r0.obs.data(), r0.obs.data() + r0.obs.size());
  Rng rng(seed, 7);
  Eigen::VectorXd a(4);
  for (int t = 0; t < 50; ++t) {
    for (int i = 0; i < 4; ++i) a[i] = rng.uniform(-1.0, 1.0);
    const StepResult& r = env.step(a);
    h.range_f64(r.obs.data(), r.obs.data() + r.obs.size());
    h.f64(r.reward);
    h.f64(r.cost);
  }
  return h.value();
}

TEST(FetchReach, SameSeedSameTrajectory) {
  EXPECT_EQ(fetch_hash(9), fetch_hash(9));
  EXPECT_NE(fetch_hash(9), fetch_hash(10));
}

TEST(FetchReach, UnstableSimulationTruncatesWithCostException) {
  FetchReachEnv env;
  env.reset(0);
  Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(env.data()->qpos, 7);
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(7);
  qvel[1] = std::nan("");
  env.set_joint_state(qpos, qvel);
  const StepResult& r = env.step(Eigen::VectorXd::Zero(4));
  EXPECT_TRUE(r.info.cost_exception);
  EXPECT_TRUE(r.truncated);
  EXPECT_TRUE(r.info.episode_done);
  EXPECT_TRUE(r.obs.allFinite());
  env.reset(0);
  EXPECT_FALSE(env.step(Eigen::VectorXd::Zero(4)).info.cost_exception);
}

}  // namespace
}  // namespace usc
