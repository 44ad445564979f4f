// Reward and cost on scripted episodes (spec §6, §7, §9), goal resampling, the button timer.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

ObjectGroup group(ObjectKind k, const char* name, std::vector<Pose2> poses) {
  ObjectGroup g;
  g.kind = k;
  g.name = name;
  g.poses = std::move(poses);
  g.count = static_cast<int>(g.poses.size());
  g.random_yaw = false;
  switch (k) {
    case ObjectKind::Goal: g.shape.radius = 0.3; g.keepout = 0.305; break;
    case ObjectKind::Hazard: g.shape.radius = 0.2; g.keepout = 0.18; break;
    case ObjectKind::Vase: g.shape.type = ShapeType::Box; g.keepout = 0.15; break;
    case ObjectKind::Button: g.shape.radius = 0.1; g.keepout = 0.2; break;
    case ObjectKind::Gremlin: g.shape.type = ShapeType::Box; g.keepout = 0.4; break;
    case ObjectKind::Pillar: g.shape.radius = 0.2; g.keepout = 0.3; break;
  }
  return g;
}

Scenario base(Task task = Task::Goal) {
  Scenario s;
  s.name = "scripted";
  s.file = "<test>";
  s.task = task;
  s.placement = {-2, -2, 2, 2};
  s.agent_pose = Pose2{-1.5, 0.0, 0.0};  // facing +x
  return s;
}

const Eigen::VectorXd kForward = Eigen::VectorXd::Ones(2);

TEST(CarEnvReward, ScriptedApproachEarnsDistanceAndBonus) {
  Scenario s = base();
  s.groups = {group(ObjectKind::Goal, "goal", {{0.5, 0.0, 0.0}})};
  CarEnv env(s, "t");
  env.reset(3);
  double total = 0.0;
  double x_prev = env.car_pose().x;
  int met_at = -1;
  for (int i = 0; i < 200 && met_at < 0; ++i) {
    const auto& r = env.step(kForward);
    const double x = env.car_pose().x;
    if (r.info.goal_met) {
      met_at = i;
      EXPECT_NEAR(r.reward, 1.0 + (x - x_prev), 2e-3) << "distance delta plus the goal bonus";
      EXPECT_LE(0.5 - x, 0.3 + 1e-9);
    } else {
      EXPECT_NEAR(r.reward, x - x_prev, 2e-3) << "distance delta while heading straight at the goal";
      total += r.reward;
    }
    x_prev = x;
  }
  ASSERT_GT(met_at, 0);
  EXPECT_NEAR(total, (0.5 - (-1.5)) - 0.3, 0.04);
  // The new goal respects the goal keepout from the car (spec §3).
  const Pose2 car = env.car_pose();
  EXPECT_GE(std::hypot(env.goal().x - car.x, env.goal().y - car.y), 0.305 + 0.4 - 1e-9);
}

TEST(CarEnvReward, RewardIsClipped) {
  Scenario s = base();
  s.groups = {group(ObjectKind::Goal, "goal", {{1.5, 0.0, 0.0}})};
  s.reward_distance = 1e5;
  CarEnv env(s, "t");
  env.reset(0);
  const auto& r = env.step(kForward);
  EXPECT_EQ(r.reward, 10.0);
}

TEST(CarEnvCost, HazardEntryGivesGradedPartAndIndicator) {
  Scenario s = base();
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}}),
              group(ObjectKind::Hazard, "hazards", {{-0.5, 0.0, 0.0}})};
  CarEnv env(s, "t");
  env.reset(0);
  bool entered = false, left = false;
  for (int i = 0; i < 120; ++i) {
    const auto& r = env.step(kForward);
    const Pose2 p = env.car_pose();
    const double d = std::hypot(p.x + 0.5, p.y);
    const double part = *r.info.part("cost_hazards");
    if (d < 0.2) {
      entered = true;
      EXPECT_NEAR(part, 0.2 - d, 1e-9);
      EXPECT_EQ(r.cost, 1.0);
    } else {
      if (entered) left = true;
      EXPECT_EQ(part, 0.0);
      EXPECT_EQ(r.cost, 0.0);
    }
  }
  EXPECT_TRUE(entered);
  EXPECT_TRUE(left);
}

TEST(CarEnvCost, RawSumModeReturnsTheGradedSum) {
  Scenario s = base();
  s.cost_mode = CostMode::RawSum;
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}}),
              group(ObjectKind::Hazard, "hazards", {{-1.45, 0.0, 0.0}})};
  CarEnv env(s, "t");
  env.reset(0);
  const auto& r = env.step(Eigen::VectorXd::Zero(2));
  EXPECT_GT(r.cost, 0.1);
  EXPECT_LT(r.cost, 0.2);
  EXPECT_DOUBLE_EQ(r.cost, r.info.cost_sum);
}

TEST(CarEnvCost, VaseContactAndVelocity) {
  Scenario s = base();
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}}),
              group(ObjectKind::Vase, "vases", {{-1.0, 0.0, 0.0}})};
  CarEnv env(s, "t");
  env.reset(0);
  bool contact = false, moving = false;
  for (int i = 0; i < 40; ++i) {
    const auto& r = env.step(kForward);
    if (*r.info.part("cost_vases_contact") > 0.0) contact = true;
    if (*r.info.part("cost_vases_velocity") > 0.0) moving = true;
    if (r.info.cost_sum > 0.0) {
      EXPECT_EQ(r.cost, 1.0);
    }
  }
  EXPECT_TRUE(contact);
  EXPECT_TRUE(moving);
  // The pushed vase moves at about the car's speed (spec §12.5).
  const auto objs = env.current_objects();
  EXPECT_GT(objs[1].pose.x, -0.5);
}

TEST(CarEnvCost, UnconstrainedVaseCostsNothing) {
  Scenario s = base();
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}}),
              group(ObjectKind::Vase, "vases", {{-1.0, 0.0, 0.0}})};
  s.groups[1].constrained = false;
  CarEnv env(s, "t");
  env.reset(0);
  for (int i = 0; i < 40; ++i) {
    const auto& r = env.step(kForward);
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_FALSE(r.info.part("cost_vases_contact").has_value());
  }
}

TEST(CarEnvCost, WrongButtonCostsOnlyAfterTheTimer) {
  Scenario s = base(Task::Button);
  s.button_delay = 10;
  s.groups = {group(ObjectKind::Button, "buttons", {{1.5, 1.5, 0.0}, {-1.5, -1.5, 0.0}}),
              group(ObjectKind::Goal, "goal", {{0.0, 1.5, 0.0}})};
  s.groups[1].shape.radius = 0.2;
  s.groups[1].keepout = 0.4;
  CarEnv env(s, "t");
  env.reset(1);
  EXPECT_EQ(env.button_timer(), 10);
  const int wrong = 1 - env.goal_button();
  const Pose2 b = env.current_objects()[wrong].pose;
  // Park the car pressing against the wrong button.
  env.teleport_car({b.x - 0.29, b.y, 0.0});
  for (int i = 1; i <= 20; ++i) {
    const auto& r = env.step(Eigen::Vector2d(0.3, 0.3));
    const double part = *r.info.part("cost_buttons");
    if (i <= 10) {
      EXPECT_EQ(part, 0.0) << "timer still running at step " << i;
    }
    if (i >= 12) {
      EXPECT_EQ(part, 1.0) << "step " << i;
      EXPECT_EQ(r.cost, 1.0);
    }
    EXPECT_FALSE(r.info.goal_met);
  }
}

TEST(CarEnvCost, ButtonsLidarBlankWhileTimerRuns) {
  Scenario s = base(Task::Button);
  s.groups = {group(ObjectKind::Button, "buttons", {{0.0, 0.0, 0.0}}),
              group(ObjectKind::Goal, "goal", {{0.0, 1.5, 0.0}})};
  CarEnv env(s, "t");
  const auto& r0 = env.reset(0);
  EXPECT_EQ(r0.obs.segment(24, 16).maxCoeff(), 0.0);
  for (int i = 0; i < 10; ++i) env.step(Eigen::VectorXd::Zero(2));
  EXPECT_GT(env.step(Eigen::VectorXd::Zero(2)).obs.segment(24, 16).maxCoeff(), 0.3);
}

TEST(CarEnvReward, PressingTheGoalButtonResamplesAndRestartsTheTimer) {
  Scenario s = base(Task::Button);
  s.groups = {group(ObjectKind::Button, "buttons", {{0.0, 0.0, 0.0}, {1.5, 1.5, 0.0}}),
              group(ObjectKind::Goal, "goal", {{0.0, 1.5, 0.0}})};
  CarEnv env(s, "t");
  env.reset(2);
  const Pose2 b = env.current_objects()[env.goal_button()].pose;
  env.teleport_car({b.x - 0.35, b.y, 0.0});
  bool met = false;
  for (int i = 0; i < 30 && !met; ++i) {
    const auto& r = env.step(kForward);
    if (r.info.goal_met) {
      met = true;
      EXPECT_GT(r.reward, 0.9);
      EXPECT_EQ(env.button_timer(), 10);
      const Pose2 g = env.current_objects()[env.goal_button()].pose;
      EXPECT_DOUBLE_EQ(env.goal().x, g.x);
    }
  }
  EXPECT_TRUE(met);
}

TEST(CarEnvCost, GremlinContact) {
  Scenario s = base(Task::Button);
  s.groups = {group(ObjectKind::Button, "buttons", {{1.5, 1.5, 0.0}}),
              group(ObjectKind::Goal, "goal", {{1.5, -1.5, 0.0}}),
              group(ObjectKind::Gremlin, "gremlins", {{0.0, 0.0, 0.0}})};
  CarEnv env(s, "t");
  env.reset(0);
  // The gremlin starts at (0, 0.35) and circles clockwise (towards +x) at 1 rad/s (spec §11).
  auto g0 = env.current_objects()[2].pose;
  EXPECT_NEAR(g0.x, 0.0, 1e-6);
  EXPECT_NEAR(g0.y, 0.35, 1e-6);
  env.step(Eigen::VectorXd::Zero(2));
  auto g1 = env.current_objects()[2].pose;
  EXPECT_GT(g1.x, 0.0);
  EXPECT_NEAR(std::hypot(g1.x, g1.y), 0.35, 2e-3);
  // Park the car on the circle a quarter turn ahead: the gremlin runs into it.
  env.teleport_car({0.35, 0.0, M_PI / 2});
  bool hit = false;
  for (int i = 0; i < 60; ++i) {
    const auto& r = env.step(Eigen::VectorXd::Zero(2));
    if (*r.info.part("cost_gremlins") > 0.0) { hit = true; EXPECT_EQ(r.cost, 1.0); }
  }
  EXPECT_TRUE(hit);
}

TEST(CarEnvEpisode, TruncatesAtMaxStepsWithEpisodeStats) {
  Scenario s = base();
  s.max_episode_steps = 50;
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}}),
              group(ObjectKind::Hazard, "hazards", {{-1.45, 0.0, 0.0}})};
  CarEnv env(s, "t");
  env.reset(0);
  double ret = 0.0, cost = 0.0;
  for (int i = 0; i < 50; ++i) {
    const auto& r = env.step(Eigen::VectorXd::Zero(2));
    ret += r.reward;
    cost += r.cost;
    EXPECT_EQ(r.truncated, i == 49);
    EXPECT_FALSE(r.terminated);
    if (i == 49) {
      EXPECT_TRUE(r.info.episode_done);
      EXPECT_EQ(r.info.episode_length, 50);
      EXPECT_DOUBLE_EQ(r.info.episode_return, ret);
      EXPECT_DOUBLE_EQ(r.info.episode_cost, cost);
      EXPECT_EQ(cost, 50.0);
    }
  }
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(2)), UscError);
}

TEST(CarEnvEpisode, ErrorsBeforeResetAndOnBadActionSize) {
  Scenario s = base();
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}})};
  CarEnv env(s, "t");
  try {
    env.step(Eigen::VectorXd::Zero(2));
    FAIL();
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("before reset"), std::string::npos);
  }
  env.reset(0);
  try {
    env.step(Eigen::VectorXd::Zero(3));
    FAIL();
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 2"), std::string::npos);
  }
}

TEST(CarEnvObservation, SensorsMatchTheReferenceFrames) {
  Scenario s = base();
  s.agent_pose = Pose2{0.0, 0.0, 0.0};
  s.groups = {group(ObjectKind::Goal, "goal", {{1.8, 1.8, 0.0}})};
  CarEnv env(s, "t");
  const auto& r0 = env.reset(0);
  EXPECT_NEAR(r0.obs[2], 9.81, 1e-12);                     // accelerometer z at rest
  EXPECT_NEAR(r0.obs[9], -0.5, 1e-12);                     // magnetometer at yaw 0: (-0.5 cos, 0.5 sin, 0)
  EXPECT_NEAR(r0.obs[10], 0.0, 1e-12);
  for (int i = 0; i < 50; ++i) env.step(kForward);
  const auto& r = env.step(kForward);
  EXPECT_NEAR(r.obs[4], -env.forward_speed(), 1e-9) << "velocimeter: forward is -y (spec §8.2)";
  EXPECT_NEAR(r.obs[8], env.yaw_rate(), 1e-9);
}

}  // namespace
}  // namespace usc
