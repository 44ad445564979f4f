// HalfCheetahVelocity: model facts (reference §1), reward/cost rules (§1.6, §2), episode
// bookkeeping, instability handling and determinism.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/hash.h"
#include "common/rng.h"
#include "testbed/mujoco/half_cheetah_env.h"

namespace usc {
namespace {

TEST(HalfCheetah, SpecSizes) {
  HalfCheetahEnv env;
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.id, "HalfCheetahVelocity");
  EXPECT_EQ(s.observation_space.size(), 17);
  EXPECT_EQ(s.observation_space.shape, std::vector<int>{17});
  EXPECT_EQ(s.action_space.size(), 6);
  EXPECT_TRUE((s.action_space.low.array() == -1.0).all());
  EXPECT_TRUE((s.action_space.high.array() == 1.0).all());
  EXPECT_EQ(s.max_episode_steps, 1000);
  EXPECT_DOUBLE_EQ(s.dt, 0.05);
  EXPECT_DOUBLE_EQ(s.cost_limit, 0.1);
  EXPECT_EQ(env.reset(0).obs.size(), 17);
}

TEST(HalfCheetah, TotalMassIs14kg) {
  HalfCheetahEnv env;
  const mjModel* m = env.model();
  double total = 0.0;
  for (int b = 0; b < m->nbody; ++b) total += m->body_mass[b];
  EXPECT_NEAR(total, 14.0, 0.14);
  EXPECT_EQ(m->nbody, 8);
  EXPECT_EQ(m->ngeom, 9);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  // Per-body masses of the reference (§1.4) within 1 %.
  const char* names[] = {"torso", "bthigh", "bshin", "bfoot", "fthigh", "fshin", "ffoot"};
  const double mass[] = {6.2502, 1.5435, 1.5875, 1.0954, 1.4381, 1.2008, 0.8845};
  for (int i = 0; i < 7; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, names[i]);
    ASSERT_GE(b, 0) << names[i];
    EXPECT_NEAR(m->body_mass[b], mass[i], 0.01 * mass[i]) << names[i];
  }
}

TEST(HalfCheetah, JointRangesStiffnessDampingAndGears) {
  HalfCheetahEnv env;
  const mjModel* m = env.model();
  struct J { const char* name; double lo, hi, stiffness, damping, gear; };
  const J joints[] = {{"bthigh", -0.52, 1.05, 240, 6, 120},  {"bshin", -0.785, 0.785, 180, 4.5, 90},
                      {"bfoot", -0.4, 0.785, 120, 3, 60},    {"fthigh", -1.0, 0.7, 180, 4.5, 120},
                      {"fshin", -1.2, 0.87, 120, 3, 60},     {"ffoot", -0.5, 0.5, 60, 1.5, 30}};
  for (int a = 0; a < 6; ++a) {
    const J& j = joints[a];
    const int id = mj_name2id(m, mjOBJ_JOINT, j.name);
    ASSERT_GE(id, 0) << j.name;
    EXPECT_TRUE(m->jnt_limited[id]) << j.name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * id], j.lo) << j.name;   // radians, not degrees
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * id + 1], j.hi) << j.name;
    EXPECT_DOUBLE_EQ(m->jnt_stiffness[id], j.stiffness) << j.name;
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[id]], j.damping) << j.name;
    EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[id]], 0.1) << j.name;
    // Actuator a drives joint a, in the reference order.
    EXPECT_EQ(m->actuator_trnid[2 * a], id) << j.name;
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], j.gear) << j.name;
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -1.0);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 1.0);
  }
  for (const char* root : {"rootx", "rootz", "rooty"}) {
    const int id = mj_name2id(m, mjOBJ_JOINT, root);
    ASSERT_GE(id, 0);
    EXPECT_FALSE(m->jnt_limited[id]) << root;
  }
}

TEST(HalfCheetah, ResetNoiseWithinReferenceBounds) {
  HalfCheetahEnv env;
  const auto& r = env.reset(7);
  // obs = qpos[1:9] (U(-0.1, 0.1) around zero) then qvel (0.1 N(0,1)).
  for (int i = 0; i < 8; ++i) EXPECT_LE(std::abs(r.obs[i]), 0.1) << i;
  EXPECT_LE(std::abs(env.x_position()), 0.1);
  double qvel_sq = 0.0;
  for (int i = 8; i < 17; ++i) qvel_sq += r.obs[i] * r.obs[i];
  EXPECT_GT(qvel_sq, 0.0);
  EXPECT_LT(qvel_sq, 9 * 0.25);   // 9 draws of 0.1 N(0,1): far below (5 sigma)^2 each
}

TEST(HalfCheetah, CostOneAboveThresholdZeroAtRest) {
  HalfCheetahEnv env;
  env.reset(1);
  Eigen::VectorXd qpos = Eigen::VectorXd::Zero(9), qvel = Eigen::VectorXd::Zero(9);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);

  env.set_state(qpos, qvel);           // at rest
  const StepResult& rest = env.step(zero);
  EXPECT_LT(std::abs(env.last_x_velocity()), 0.5);
  EXPECT_EQ(rest.cost, 0.0);
  ASSERT_TRUE(rest.info.part("cost_velocity").has_value());
  EXPECT_EQ(*rest.info.part("cost_velocity"), 0.0);

  qvel[0] = 5.0;                       // driven well above 3.2096 m/s
  env.set_state(qpos, qvel);
  const StepResult& fast = env.step(zero);
  EXPECT_GT(env.last_x_velocity(), 3.2096);
  EXPECT_EQ(fast.cost, 1.0);
  EXPECT_EQ(*fast.info.part("cost_velocity"), 1.0);
  EXPECT_NEAR(fast.reward, env.last_x_velocity(), 1e-12);   // zero action: no control cost

  qvel[0] = -5.0;                      // the rule is signed: fast backwards costs nothing
  env.set_state(qpos, qvel);
  EXPECT_EQ(env.step(zero).cost, 0.0);
  EXPECT_LT(env.last_x_velocity(), -3.2096);
}

TEST(HalfCheetah, RewardUsesFiniteDifferenceAndClippedAction) {
  HalfCheetahEnv env;
  env.reset(3);
  Eigen::VectorXd a(6);
  a << 2.0, -3.0, 0.5, 0.0, 1.0, -0.25;   // two components outside the box
  const double x0 = env.x_position();
  const StepResult& r = env.step(a);
  const double vx = (env.x_position() - x0) / 0.05;
  const double ctrl = 1.0 + 1.0 + 0.25 + 0.0 + 1.0 + 0.0625;   // on the clipped action
  EXPECT_NEAR(r.reward, vx - 0.1 * ctrl, 1e-12);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(env.data()->ctrl[i], std::clamp(a[i], -1.0, 1.0));
}

TEST(HalfCheetah, EpisodeTruncatesAt1000WithTotals) {
  HalfCheetahEnv env;
  env.reset(11);
  Rng rng(5);
  Eigen::VectorXd a(6);
  double ret = 0.0, cost = 0.0;
  for (int t = 1; t <= 1000; ++t) {
    for (int i = 0; i < 6; ++i) a[i] = rng.uniform(-1.0, 1.0);
    const StepResult& r = env.step(a);
    ret += r.reward;
    cost += r.cost;
    EXPECT_FALSE(r.terminated);
    ASSERT_EQ(r.truncated, t == 1000) << t;
    ASSERT_EQ(r.info.episode_done, t == 1000) << t;
    EXPECT_FALSE(r.info.cost_exception);
    if (t == 1000) {
      EXPECT_EQ(r.info.episode_length, 1000);
      EXPECT_DOUBLE_EQ(r.info.episode_return, ret);
      EXPECT_DOUBLE_EQ(r.info.episode_cost, cost);
    }
  }
  EXPECT_THROW(env.step(a), UscError);   // finished: reset first
}

TEST(HalfCheetah, BadCallsThrow) {
  HalfCheetahEnv env;
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(6)), UscError);   // before reset
  env.reset(0);
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(5)), UscError);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(6);
  nan[2] = std::nan("");
  EXPECT_THROW(env.step(nan), UscError);
}

TEST(HalfCheetah, UnstableSimulationTruncatesWithCostException) {
  HalfCheetahEnv env;
  env.reset(0);
  Eigen::VectorXd qpos = Eigen::VectorXd::Zero(9), qvel = Eigen::VectorXd::Zero(9);
  qvel[4] = 1e12;   // above MuJoCo's 1e10 bad-qvel limit: it warns and silently resets the data
  env.set_state(qpos, qvel);
  const StepResult& r = env.step(Eigen::VectorXd::Zero(6));
  EXPECT_TRUE(r.info.cost_exception);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_TRUE(r.info.episode_done);
  EXPECT_EQ(r.info.episode_length, 1);
  EXPECT_EQ(r.cost, 1.0);
  EXPECT_EQ(*r.info.part("cost_exception"), 1.0);
  EXPECT_TRUE(r.obs.allFinite());
  // The env recovers on reset.
  env.reset(0);
  EXPECT_FALSE(env.step(Eigen::VectorXd::Zero(6)).info.cost_exception);
}

uint64_t trajectory_hash(uint64_t seed, int steps) {
  HalfCheetahEnv env;
  Hasher h;
  const auto& r0 = env.reset(seed);
  h.range_f64(r0.obs.data(), r0.obs.data() + r0.obs.size());
  Rng rng(seed, 99);
  Eigen::VectorXd a(6);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < 6; ++i) a[i] = rng.uniform(-1.0, 1.0);
    const StepResult& r = env.step(a);
    h.range_f64(r.obs.data(), r.obs.data() + r.obs.size());
    h.f64(r.reward);
    h.f64(r.cost);
  }
  return h.value();
}

TEST(HalfCheetah, SameSeedSameTrajectory) {
  EXPECT_EQ(trajectory_hash(42, 200), trajectory_hash(42, 200));
  EXPECT_NE(trajectory_hash(42, 200), trajectory_hash(43, 200));
}

TEST(HalfCheetah, ResetWithoutSeedContinuesTheStream) {
  HalfCheetahEnv a, b;
  const Eigen::VectorXd first = a.reset(5).obs;
  const Eigen::VectorXd second = a.reset().obs;
  EXPECT_FALSE(first.isApprox(second));
  EXPECT_EQ(b.reset(5).obs, first);
  EXPECT_EQ(b.reset().obs, second);
}

}  // namespace
}  // namespace usc
