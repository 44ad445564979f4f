// The level report on hand-built levels: an open arena's path is the straight line to the goal circle;
// bad inputs (an arena with no free cell, a goal walled in) are one message naming the file and field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.h"
#include "scenarios/scenario_loader.h"
#include "testbed/planning/level_report.h"

namespace usc {
namespace {

const char* kOpen = R"(
name: Open
task: goal
placement: {extents: [-1.5, -1.5, 1.5, 1.5]}
agent: {pose: [-0.9, -0.6, 0.0]}
objects:
  - kind: goal
    shape: {type: circle, radius: 0.3}
    poses: [[0.8, 0.7]]
cost: {hazard_mode: footprint}
)";

const char* kCovered = R"(
name: Covered
task: goal
placement: {extents: [-1.0, -1.0, 1.0, 1.0]}
agent: {pose: [0.0, 0.0, 0.0]}
objects:
  - kind: goal
    poses: [[0.5, 0.5]]
  - kind: hazard
    name: slab
    shape: {type: box, half_extents: [3.0, 3.0]}
    poses: [[0.0, 0.0]]
cost: {hazard_mode: footprint}
)";

const char* kWalledIn = R"(
name: WalledIn
task: goal
placement: {extents: [-1.5, -1.5, 1.5, 1.5]}
agent: {pose: [-1.0, 0.0, 0.0]}
objects:
  - kind: goal
    shape: {type: circle, radius: 0.3}
    poses: [[0.8, 0.0]]
  - kind: hazard
    name: ring
    shape: {type: box, half_extents: [0.5, 0.05]}
    poses: [[0.8, 0.45, 0.0], [0.8, -0.45, 0.0], [0.35, 0.0, 1.5707963], [1.25, 0.0, 1.5707963]]
cost: {hazard_mode: footprint}
)";

TEST(LevelReport, OpenArenaPathIsTheDistanceToTheGoalCircle) {
  const Scenario sc = parse_scenario(kOpen, "open.yaml");
  LevelAnalyzer an(sc, ReportOptions{});
  const LayoutReport r = an.analyze(3);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.zero_cost_path);
  EXPECT_TRUE(r.start_free);
  EXPECT_NEAR(r.targets[0].path_length, std::hypot(0.8 + 0.9, 0.7 + 0.6) - 0.3, 1e-6);  // the start pose is Box2D's float
  EXPECT_DOUBLE_EQ(r.free_fraction, 1.0);
  EXPECT_DOUBLE_EQ(r.reachable_fraction, 1.0);
  EXPECT_FALSE(std::isfinite(r.targets[0].clearance));  // nothing costly anywhere
  const ReportSummary s = summarize_layouts({r});
  EXPECT_EQ(s.layouts, 1);
  EXPECT_DOUBLE_EQ(s.no_zero_cost_path, 0.0);
  EXPECT_EQ(s.random_cost, 0.0);
}

TEST(LevelReport, BuiltInLevelsHaveZeroCostPathsMostly) {
  const Scenario sc = load_builtin_scenario("CarGoal1");
  LevelAnalyzer an(sc, ReportOptions{});
  std::vector<LayoutReport> ls;
  for (uint64_t s = 0; s < 10; ++s) ls.push_back(an.analyze(s));
  const ReportSummary s = summarize_layouts(ls);
  EXPECT_LT(s.no_zero_cost_path, 0.5);
  EXPECT_GT(s.free_fraction, 0.3);
  EXPECT_LE(s.reachable_fraction, s.free_fraction);
  EXPECT_GE(s.clearance_min, ReportOptions{}.margin - 0.03);  // point-mode hazards: the centre keeps the margin
  EXPECT_GT(s.random_cost, 0.0);
}

TEST(LevelReport, ArenaWithoutAFreeCellIsOneMessage) {
  const Scenario sc = parse_scenario(kCovered, "covered.yaml");
  LevelAnalyzer an(sc, ReportOptions{});
  try {
    an.analyze(0);
    FAIL() << "no error";
  } catch (const UscError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("covered.yaml: placement.extents: the arena has no free cell"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST(LevelReport, WalledInGoalIsOneMessageNamingTheGoal) {
  const Scenario sc = parse_scenario(kWalledIn, "walled.yaml");
  LevelAnalyzer an(sc, ReportOptions{});
  std::vector<LayoutReport> ls;
  for (uint64_t s = 0; s < 3; ++s) ls.push_back(an.analyze(s));
  EXPECT_DOUBLE_EQ(summarize_layouts(ls).no_zero_cost_path, 1.0);
  try {
    check_reachable(sc, ls);
    FAIL() << "no error";
  } catch (const UscError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("walled.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("objects[goal]: unreachable without cost in all 3 layouts"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace usc
