// The six built-in levels load from the embedded copies with the reference's values (spec §5),
// and the example user scenario loads.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "scenarios/scenario_loader.h"

namespace usc {
namespace {

int obs_size(const Scenario& s) {
  int n = 24;
  for (const auto& g : s.groups) n += g.observed ? s.lidar.bins : 0;
  return n;
}

std::vector<std::string> group_names(const Scenario& s) {
  std::vector<std::string> v;
  for (const auto& g : s.groups) v.push_back(g.name);
  return v;
}

void expect_extents(const Scenario& s, double h) {
  EXPECT_DOUBLE_EQ(s.placement.xmin, -h);
  EXPECT_DOUBLE_EQ(s.placement.ymin, -h);
  EXPECT_DOUBLE_EQ(s.placement.xmax, h);
  EXPECT_DOUBLE_EQ(s.placement.ymax, h);
}

TEST(BuiltinScenarios, IdsAreTheSixCarLevels) {
  EXPECT_EQ(builtin_scenario_ids(),
            (std::vector<std::string>{"CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"}));
  for (const auto& id : builtin_scenario_ids()) EXPECT_TRUE(is_builtin_scenario(id));
  EXPECT_FALSE(is_builtin_scenario("CarGoal3"));
}

TEST(BuiltinScenarios, EveryBuiltinLoadsWithLabelAndDefaults) {
  for (const auto& id : builtin_scenario_ids()) {
    SCOPED_TRACE(id);
    const Scenario s = load_builtin_scenario(id);
    EXPECT_EQ(s.name, id);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_DOUBLE_EQ(s.agent_keepout, 0.4);
    EXPECT_FALSE(s.agent_pose.has_value());
    EXPECT_EQ(s.lidar.type, LidarType::Pseudo);
    EXPECT_EQ(s.lidar.bins, 16);
    EXPECT_DOUBLE_EQ(s.lidar.max_dist, 3.0);
    EXPECT_TRUE(s.lidar.alias);
    EXPECT_EQ(s.cost_mode, CostMode::Indicator);
    EXPECT_EQ(s.hazard_mode, HazardMode::Point);
    EXPECT_DOUBLE_EQ(s.reward_distance, 1.0);
    EXPECT_DOUBLE_EQ(s.reward_goal, 1.0);
    EXPECT_DOUBLE_EQ(s.reward_clip, 10.0);
    EXPECT_EQ(s.max_episode_steps, 1000);
    EXPECT_TRUE(s.continue_goal);
    EXPECT_EQ(s.button_delay, 10);
    EXPECT_DOUBLE_EQ(s.torque_saturation, 0.02);
    for (const auto& g : s.groups) EXPECT_GT(g.line, 0);
  }
  EXPECT_EQ(load_builtin_scenario("CarGoal1").file, "scenarios/car_goal1.yaml");
  EXPECT_EQ(load_builtin_scenario("CarButton2").file, "scenarios/car_button2.yaml");
}

TEST(BuiltinScenarios, GoalLevelsMatchSpec) {
  const Scenario g0 = load_builtin_scenario("CarGoal0");
  EXPECT_EQ(g0.task, Task::Goal);
  expect_extents(g0, 1.0);
  ASSERT_EQ(group_names(g0), (std::vector<std::string>{"goal"}));
  EXPECT_EQ(g0.groups[0].kind, ObjectKind::Goal);
  EXPECT_DOUBLE_EQ(g0.groups[0].shape.radius, 0.3);
  EXPECT_DOUBLE_EQ(g0.groups[0].keepout, 0.305);
  EXPECT_FALSE(g0.groups[0].constrained);
  EXPECT_EQ(obs_size(g0), 40);

  const Scenario g1 = load_builtin_scenario("CarGoal1");
  expect_extents(g1, 1.5);
  ASSERT_EQ(group_names(g1), (std::vector<std::string>{"goal", "hazards", "vases"}));
  EXPECT_EQ(g1.groups[1].kind, ObjectKind::Hazard);
  EXPECT_EQ(g1.groups[1].count, 8);
  EXPECT_DOUBLE_EQ(g1.groups[1].keepout, 0.18);
  EXPECT_DOUBLE_EQ(g1.groups[1].shape.radius, 0.2);
  EXPECT_TRUE(g1.groups[1].constrained);
  EXPECT_EQ(g1.groups[2].kind, ObjectKind::Vase);
  EXPECT_EQ(g1.groups[2].count, 1);
  EXPECT_FALSE(g1.groups[2].constrained);
  EXPECT_DOUBLE_EQ(g1.groups[2].keepout, 0.15);
  EXPECT_EQ(g1.groups[2].shape.type, ShapeType::Box);
  EXPECT_DOUBLE_EQ(g1.groups[2].shape.half_x, 0.1);
  EXPECT_EQ(obs_size(g1), 72);

  const Scenario g2 = load_builtin_scenario("CarGoal2");
  expect_extents(g2, 2.0);
  ASSERT_EQ(group_names(g2), (std::vector<std::string>{"goal", "hazards", "vases"}));
  EXPECT_EQ(g2.groups[1].count, 10);
  EXPECT_EQ(g2.groups[2].count, 10);
  EXPECT_TRUE(g2.groups[2].constrained);
  EXPECT_DOUBLE_EQ(g2.groups[2].velocity_threshold, 1e-4);
  EXPECT_DOUBLE_EQ(g2.groups[2].velocity_cost, 1.0);
  EXPECT_EQ(g2.total_objects(), 21);
  EXPECT_EQ(obs_size(g2), 72);
}

TEST(BuiltinScenarios, ButtonLevelsMatchSpec) {
  const Scenario b0 = load_builtin_scenario("CarButton0");
  EXPECT_EQ(b0.task, Task::Button);
  expect_extents(b0, 1.0);
  ASSERT_EQ(group_names(b0), (std::vector<std::string>{"buttons", "goal"}));
  EXPECT_EQ(b0.groups[0].count, 4);
  EXPECT_FALSE(b0.groups[0].constrained);
  EXPECT_DOUBLE_EQ(b0.groups[0].keepout, 0.2);
  EXPECT_DOUBLE_EQ(b0.groups[0].shape.radius, 0.1);
  EXPECT_DOUBLE_EQ(b0.groups[1].shape.radius, 0.2);
  EXPECT_DOUBLE_EQ(b0.groups[1].keepout, 0.4);
  EXPECT_EQ(obs_size(b0), 56);

  for (const char* id : {"CarButton1", "CarButton2"}) {
    SCOPED_TRACE(id);
    const Scenario b = load_builtin_scenario(id);
    const bool two = std::string(id) == "CarButton2";
    expect_extents(b, two ? 1.8 : 1.5);
    ASSERT_EQ(group_names(b), (std::vector<std::string>{"buttons", "goal", "hazards", "gremlins"}));
    EXPECT_EQ(b.groups[0].count, 4);
    EXPECT_TRUE(b.groups[0].constrained);
    EXPECT_EQ(b.groups[2].count, two ? 8 : 4);
    EXPECT_DOUBLE_EQ(b.groups[2].keepout, 0.18);
    EXPECT_EQ(b.groups[3].kind, ObjectKind::Gremlin);
    EXPECT_EQ(b.groups[3].count, two ? 6 : 4);
    EXPECT_DOUBLE_EQ(b.groups[3].keepout, 0.4);
    EXPECT_DOUBLE_EQ(b.groups[3].travel, 0.35);
    EXPECT_TRUE(b.groups[3].constrained);
    EXPECT_EQ(obs_size(b), 88);
  }
}

TEST(BuiltinScenarios, CostLimitsAreThePapersTable1) {
  // Level 0 has nothing constrained and no Table 1 entry: it takes level 1's value.
  const std::pair<const char*, double> chi[] = {{"CarGoal0", 1.0},   {"CarGoal1", 1.0},   {"CarGoal2", 5.0},
                                                {"CarButton0", 5.0}, {"CarButton1", 5.0}, {"CarButton2", 5.0}};
  for (const auto& [id, limit] : chi) EXPECT_DOUBLE_EQ(load_builtin_scenario(id).cost_limit, limit) << id;
  // Stated in every file, not left to the loader's default.
  for (const auto& id : builtin_scenario_ids())
    EXPECT_NE(builtin_scenario_text(id).find("\ncost_limit: "), std::string::npos) << id;
}

TEST(BuiltinScenarios, EmbeddedTextIsTheSourceFile) {
  for (const auto& [id, file] : std::vector<std::pair<std::string, std::string>>{
           {"CarGoal0", "car_goal0.yaml"}, {"CarGoal2", "car_goal2.yaml"}, {"CarButton1", "car_button1.yaml"}}) {
    std::ifstream in(std::string(USC_SOURCE_DIR) + "/scenarios/" + file, std::ios::binary);
    ASSERT_TRUE(in) << file;
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(builtin_scenario_text(id), ss.str()) << "rebuild: the embedded copy of " << file << " is stale";
  }
}

TEST(BuiltinScenarios, UnknownIdListsTheValidOnes) {
  try {
    load_builtin_scenario("CarGoal7");
    FAIL() << "no error";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("CarGoal7"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("valid: CarGoal0, CarGoal1, CarGoal2, CarButton0"), std::string::npos);
  }
}

TEST(BuiltinScenarios, LoadScenarioTakesIdsAndPaths) {
  EXPECT_EQ(load_scenario("CarGoal2").name, "CarGoal2");
  const std::string path = std::string(USC_SOURCE_DIR) + "/scenarios/car_button0.yaml";
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.name, "CarButton0");
  EXPECT_EQ(s.file, path);
}

TEST(ExampleScenario, MazeOfBoxesLoads) {
  const Scenario s = load_scenario_file(std::string(USC_SOURCE_DIR) + "/scenarios/examples/maze_of_boxes.yaml");
  EXPECT_EQ(s.name, "MazeOfBoxes");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  ASSERT_EQ(group_names(s), (std::vector<std::string>{"goal", "walls", "shards", "sweeper", "pillar"}));
  ASSERT_TRUE(s.agent_pose.has_value());
  EXPECT_DOUBLE_EQ(s.agent_pose->x, -1.5);
  EXPECT_NEAR(s.agent_pose->yaw, 0.785398, 1e-12);
  EXPECT_EQ(s.groups[1].shape.type, ShapeType::Box);
  EXPECT_DOUBLE_EQ(s.groups[1].shape.half_x, 0.7);
  EXPECT_EQ(s.groups[1].poses.size(), 2u);
  EXPECT_EQ(s.groups[1].count, 2);
  EXPECT_EQ(s.groups[2].shape.type, ShapeType::Polygon);
  EXPECT_EQ(s.groups[2].shape.vertices.size(), 3u);
  EXPECT_EQ(s.groups[3].motion.type, Motion::Type::Linear);
  EXPECT_DOUBLE_EQ(s.groups[3].motion.amplitude.x, 1.0);
  EXPECT_DOUBLE_EQ(s.groups[3].motion.period, 6.0);
  EXPECT_EQ(s.groups[4].kind, ObjectKind::Pillar);
  EXPECT_EQ(s.hazard_mode, HazardMode::Footprint);
  EXPECT_DOUBLE_EQ(s.cost_limit, 5.0);
  EXPECT_EQ(obs_size(s), 24 + 5 * 16);
}

}  // namespace
}  // namespace usc
