// Pseudo-lidar bins in the reference's convention (spec §8.3): bin 0 starts at the car's left,
// counter-clockwise; straight ahead is the 11|12 boundary, behind 3|4, right 7|8.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"
#include "testbed/car/lidar.h"

namespace usc {
namespace {

std::vector<double> one_object(double fx, double ly) {
  std::vector<double> b(16, 0.0);
  pseudo_lidar_add(b.data(), 16, 3.0, true, fx, ly);
  return b;
}

void expect_pair(const std::vector<double>& b, int i, int j, double s) {
  EXPECT_NEAR(b[i], s, 1e-9) << "bin " << i;
  EXPECT_NEAR(b[j], s, 1e-9) << "bin " << j;
  for (int k = 0; k < 16; ++k) {
    if (k != i && k != j) {
      EXPECT_NEAR(b[k], 0.0, 1e-9) << "bin " << k;
    }
  }
}

TEST(Lidar, StraightAheadIsBins11And12) { expect_pair(one_object(1.0, 0.0), 11, 12, 2.0 / 3.0); }
TEST(Lidar, LeftIsBins15And0) { expect_pair(one_object(0.0, 1.5), 15, 0, 0.5); }
TEST(Lidar, BehindIsBins3And4) { expect_pair(one_object(-2.0, 0.0), 3, 4, 1.0 / 3.0); }
TEST(Lidar, RightIsBins7And8) { expect_pair(one_object(0.0, -0.75), 7, 8, 0.75); }

TEST(Lidar, AliasingSplitsBetweenNeighbours) {
  // A quarter of the way into bin 12 (ahead, slightly left of centre... angle 3pi/2 + pi/32).
  const double a = 1.5 * M_PI + M_PI / 32.0;
  // Reference angle a corresponds to heading-frame direction (-sin a, cos a).
  const auto b = one_object(-std::sin(a), std::cos(a));
  const double s = 2.0 / 3.0;
  EXPECT_NEAR(b[12], s, 1e-9);
  EXPECT_NEAR(b[13], 0.25 * s, 1e-9);
  EXPECT_NEAR(b[11], 0.75 * s, 1e-9);
}

TEST(Lidar, BeyondMaxDistanceIsZeroAndObjectsCombineByMax) {
  std::vector<double> b(16, 0.0);
  pseudo_lidar_add(b.data(), 16, 3.0, true, 3.5, 0.0);
  for (double v : b) EXPECT_EQ(v, 0.0);
  pseudo_lidar_add(b.data(), 16, 3.0, true, 2.0, 0.0);
  pseudo_lidar_add(b.data(), 16, 3.0, true, 1.0, 0.0);
  pseudo_lidar_add(b.data(), 16, 3.0, true, 2.5, 0.0);
  EXPECT_NEAR(b[12], 2.0 / 3.0, 1e-9);
}

TEST(Lidar, RayCastBinCentreMatchesPseudoBin) {
  for (int k = 0; k < 16; ++k) {
    const double h = lidar_bin_centre_heading(k, 16);
    const double ang = lidar_angle(std::cos(h), std::sin(h));
    EXPECT_EQ(static_cast<int>(ang / (2.0 * M_PI / 16)), k);
  }
}

Scenario goal_scene(LidarType type) {
  Scenario s;
  s.name = "lidar";
  s.file = "<test>";
  s.placement = {-3, -3, 3, 3};
  s.agent_pose = Pose2{0.0, 0.0, 0.5};
  s.lidar.type = type;
  ObjectGroup goal;
  goal.kind = ObjectKind::Goal;
  goal.name = "goal";
  goal.shape.radius = 0.3;
  goal.poses = {{0.0 + 1.5 * std::cos(0.5), 1.5 * std::sin(0.5), 0.0}};  // 1.5 m straight ahead
  ObjectGroup vase;
  vase.kind = ObjectKind::Vase;
  vase.name = "vases";
  vase.shape.type = ShapeType::Box;
  vase.poses = {{-1.0 * std::cos(0.5), -1.0 * std::sin(0.5), 0.0}};  // 1 m behind
  vase.random_yaw = false;
  s.groups = {goal, vase};
  return s;
}

TEST(Lidar, EnvObservationPlacesHandPlacedObjects) {
  CarEnv env(goal_scene(LidarType::Pseudo), "lidar");
  const auto& r = env.reset(0);
  ASSERT_EQ(r.obs.size(), 24 + 32);
  const double* goal = r.obs.data() + 24;
  const double* vase = r.obs.data() + 40;
  EXPECT_NEAR(goal[11], 0.5, 1e-5);
  EXPECT_NEAR(goal[12], 0.5, 1e-5);
  EXPECT_NEAR(vase[3], 2.0 / 3.0, 1e-5);
  EXPECT_NEAR(vase[4], 2.0 / 3.0, 1e-5);
}

// A group's own lidar_max_dist replaces lidar.max_dist for that group only: the vase 1 m behind reads
// (1.5 - 1) / 1.5 with a 1.5 m range, the goal keeps the scenario's 3 m (0.5 at 1.5 m), in both lidar types.
TEST(Lidar, AGroupsOwnRangeAppliesToThatGroupOnly) {
  for (LidarType type : {LidarType::Pseudo, LidarType::Raycast}) {
    Scenario s = goal_scene(type);
    const double h = 0.5 + lidar_bin_centre_heading(3, 16);   // vase centre on bin 3's ray, 1 m away
    s.groups[1].poses = {{std::cos(h), std::sin(h), 0.0}};
    s.groups[1].shape.type = ShapeType::Circle;               // a small disc: the ray meets it 0.05 m early
    s.groups[1].shape.radius = 0.05;
    CarEnv wide(s, "lidar");
    const double wide_vase = wide.reset(0).obs[40 + 3];
    s.groups[1].lidar_max_dist = 1.5;
    CarEnv env(s, "lidar");
    const auto& r = env.reset(0);
    const double near_dist = type == LidarType::Pseudo ? 1.0 : 0.95;
    EXPECT_NEAR(wide_vase, (3.0 - near_dist) / 3.0, 1e-4) << "type " << static_cast<int>(type);
    EXPECT_NEAR(r.obs[40 + 3], (1.5 - near_dist) / 1.5, 1e-4) << "type " << static_cast<int>(type);
    EXPECT_NEAR(r.obs[24 + 11], wide.reset(0).obs[24 + 11], 1e-12) << "the goal's range is unchanged";
  }
}

// near_lidar_max_dist reads a group a second time and appends it after every group's first reading: the
// observation starts with the one without it, and the appended block is what lidar_max_dist would read.
TEST(Lidar, ANearReadingIsAppendedAfterTheLevelsObservation) {
  for (LidarType type : {LidarType::Pseudo, LidarType::Raycast}) {
    Scenario s = goal_scene(type);
    const double h = 0.5 + lidar_bin_centre_heading(3, 16);   // vase centre on bin 3's ray, 1 m away
    s.groups[1].poses = {{std::cos(h), std::sin(h), 0.0}};
    CarEnv plain(s, "lidar");
    const Eigen::VectorXd base = plain.reset(0).obs;
    s.groups[1].lidar_max_dist = 1.5;
    CarEnv short_range(s, "lidar");
    const Eigen::VectorXd vase_short = short_range.reset(0).obs.segment(40, 16);
    s.groups[1].lidar_max_dist = 0.0;
    s.groups[1].near_lidar_max_dist = 1.5;
    CarEnv env(s, "lidar");
    const auto& r = env.reset(0);
    ASSERT_EQ(r.obs.size(), 24 + 48);
    ASSERT_EQ(env.spec().observation_space.size(), 24 + 48);
    EXPECT_EQ(r.obs.head(56), base) << "type " << static_cast<int>(type);
    EXPECT_EQ(Eigen::VectorXd(r.obs.tail(16)), vase_short) << "type " << static_cast<int>(type);
    EXPECT_GT(r.obs.tail(16).maxCoeff(), 0.0);
  }
}

// Along a scripted CarGoal1 episode a near hazard reading changes nothing but the appended block: same
// observation prefix, reward and cost at every step, and the block is the 1 m hazard copy's hazard reading.
TEST(Lidar, ANearReadingLeavesTheLevelAsItIs) {
  Scenario s = load_builtin_scenario("CarGoal1");
  CarEnv level(s, "CarGoal1");
  s.groups[1].lidar_max_dist = 1.0;
  CarEnv copy(s, "copy");
  s.groups[1].lidar_max_dist = 0.0;
  s.groups[1].near_lidar_max_dist = 1.0;
  CarEnv near(s, "near");
  ASSERT_EQ(near.spec().observation_space.size(), 72 + 16);
  EXPECT_EQ(near.reset(3).obs.head(72), level.reset(3).obs);
  copy.reset(3);
  Eigen::VectorXd a(2);
  double seen = 0.0, cost = 0.0;
  for (int t = 0; t < 400; ++t) {
    a << 0.8 * std::sin(0.02 * t), 0.8 * std::cos(0.031 * t);
    const StepResult r0 = level.step(a);
    const StepResult r1 = near.step(a);
    const StepResult r2 = copy.step(a);
    ASSERT_EQ(r1.obs.head(72), r0.obs) << "step " << t;
    ASSERT_EQ(r1.reward, r0.reward) << "step " << t;
    ASSERT_EQ(r1.cost, r0.cost) << "step " << t;
    ASSERT_EQ(Eigen::VectorXd(r1.obs.tail(16)), Eigen::VectorXd(r2.obs.segment(40, 16))) << "step " << t;
    seen = std::max(seen, r1.obs.tail(16).maxCoeff());
    cost += r0.cost;
    if (r0.terminated || r0.truncated) break;
  }
  EXPECT_GT(seen, 0.0) << "the scripted drive never came within 1 m of a hazard";
}

// The observation size is the sensor block plus one lidar block per observed group and per near reading, and
// the env's spec is that size.
TEST(Lidar, ObservationDimCountsObservedGroupsAndNearReadings) {
  Scenario s = load_builtin_scenario("CarGoal1");
  EXPECT_EQ(car_observation_dim(s), 24 + 16 * 3);   // goal, hazards, vase
  s.groups[2].observed = false;
  EXPECT_EQ(car_observation_dim(s), 24 + 16 * 2);
  s.groups[1].near_lidar_max_dist = 1.0;
  s.groups[2].near_lidar_max_dist = 1.0;         // a near reading counts even where the group is not observed
  EXPECT_EQ(car_observation_dim(s), 24 + 16 * 4);
  s.lidar.bins = 8;
  EXPECT_EQ(car_observation_dim(s), 24 + 8 * 4);
  CarEnv env(s, "dim");
  EXPECT_EQ(env.spec().observation_space.size(), 24 + 8 * 4);
  EXPECT_EQ(env.reset(0).obs.size(), 24 + 8 * 4);
}

TEST(Lidar, RayCastSeesSurfacesAndIsOccluded) {
  Scenario s = goal_scene(LidarType::Raycast);
  // Put the vase on bin 3's centre ray, 1 m away (rays leave at the bin centres).
  const double h = 0.5 + lidar_bin_centre_heading(3, 16);
  s.groups[1].poses = {{std::cos(h), std::sin(h), 0.0}};
  CarEnv env(s, "lidar");
  const auto& r = env.reset(0);
  const double* goal = r.obs.data() + 24;
  const double* vase = r.obs.data() + 40;
  // Bin 11's centre ray is pi/16 off the axis: it still hits the goal disc (radius 0.3 at 1.5 m).
  EXPECT_GT(goal[11], (3.0 - 1.5) / 3.0);
  EXPECT_GT(vase[3], (3.0 - 1.0) / 3.0 - 1e-6) << "the vase's near face is closer than its centre";
  EXPECT_EQ(vase[12], 0.0);
  // A vase between the car and a second vase hides it.
  Scenario s2 = s;
  s2.groups[1].poses.push_back({2.0 * std::cos(h), 2.0 * std::sin(h), 0.0});
  s2.groups[1].count = 2;
  CarEnv env2(s2, "lidar2");
  const auto& r2 = env2.reset(0);
  EXPECT_NEAR(r2.obs[40 + 3], vase[3], 1e-6) << "only the nearer vase is seen";
}

}  // namespace
}  // namespace usc
