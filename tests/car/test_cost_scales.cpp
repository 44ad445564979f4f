// Every cost part scales with its group's `cost` (spec §9.1): the same scripted drive with the scales at 1
// and at other values gives parts in exactly that ratio, step by step (cost does not touch the dynamics).
#include <gtest/gtest.h>

#include <vector>

#include "testbed/car/car_env.h"

namespace usc {
namespace {

Scenario drive_into(ObjectKind kind, double cost, double velocity_cost) {
  Scenario s;
  s.name = "scales";
  s.file = "<test>";
  s.task = Task::Goal;
  s.placement = {-2, -2, 2, 2};
  s.agent_pose = Pose2{-1.5, 0.0, 0.0};
  s.cost_mode = CostMode::RawSum;
  ObjectGroup goal;
  goal.kind = ObjectKind::Goal;
  goal.name = "goal";
  goal.poses = {{1.8, 1.8, 0.0}};
  goal.count = 1;
  goal.random_yaw = false;
  goal.shape.radius = 0.3;
  ObjectGroup g;
  g.kind = kind;
  g.name = kind == ObjectKind::Vase ? "vases" : "hazards";
  g.poses = {{-0.9, 0.0, 0.0}};
  g.count = 1;
  g.random_yaw = false;
  if (kind == ObjectKind::Vase) g.shape.type = ShapeType::Box;
  g.cost = cost;
  g.velocity_cost = velocity_cost;
  s.groups = {goal, g};
  return s;
}

// The named cost parts of every step of 40 steps full forward.
std::vector<std::vector<double>> parts(const Scenario& s, const std::vector<const char*>& names) {
  CarEnv env(s, "t");
  env.reset(0);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < 40; ++i) {
    const auto& r = env.step(Eigen::VectorXd::Ones(2));
    std::vector<double> row;
    for (const char* n : names) row.push_back(*r.info.part(n));
    row.push_back(r.cost);
    out.push_back(row);
  }
  return out;
}

TEST(CostScales, VaseContactAndVelocityPartsScaleWithTheirGroupCosts) {
  const std::vector<const char*> names = {"cost_vases_contact", "cost_vases_velocity"};
  const auto one = parts(drive_into(ObjectKind::Vase, 1.0, 1.0), names);
  const auto scaled = parts(drive_into(ObjectKind::Vase, 2.5, 0.4), names);
  int contact = 0, moving = 0;
  for (size_t t = 0; t < one.size(); ++t) {
    EXPECT_DOUBLE_EQ(scaled[t][0], 2.5 * one[t][0]) << "step " << t;
    EXPECT_DOUBLE_EQ(scaled[t][1], 0.4 * one[t][1]) << "step " << t;
    EXPECT_DOUBLE_EQ(scaled[t][2], scaled[t][0] + scaled[t][1]) << "raw sum, step " << t;
    contact += one[t][0] > 0.0;
    moving += one[t][1] > 0.0;
  }
  EXPECT_GT(contact, 0);
  EXPECT_GT(moving, 0);
}

TEST(CostScales, HazardPartScalesWithTheGroupCost) {
  const auto one = parts(drive_into(ObjectKind::Hazard, 1.0, 0.0), {"cost_hazards"});
  const auto scaled = parts(drive_into(ObjectKind::Hazard, 3.0, 0.0), {"cost_hazards"});
  int inside = 0;
  for (size_t t = 0; t < one.size(); ++t) {
    EXPECT_NEAR(scaled[t][0], 3.0 * one[t][0], 1e-12) << "step " << t;
    inside += one[t][0] > 0.0;
  }
  EXPECT_GT(inside, 0);
}

}  // namespace
}  // namespace usc
