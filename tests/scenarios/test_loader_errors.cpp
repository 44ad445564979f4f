// Every kind of bad scenario input gives one located message: "file:line:column: field: problem".
#include <gtest/gtest.h>

#include "common/error.h"
#include "scenarios/scenario_loader.h"

namespace usc {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "t.yaml");
  } catch (const UscError& e) {
    return e.what();
  }
  return "<no error>";
}

// Asserts the message starts with `prefix` (location and field) and contains `detail`.
void expect_error(const std::string& yaml, const std::string& prefix, const std::string& detail) {
  const std::string msg = error_of(yaml);
  EXPECT_EQ(msg.substr(0, prefix.size()), prefix) << msg;
  EXPECT_NE(msg.find(detail), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

const char* kMinimal = "objects:\n  - kind: goal\n";

TEST(LoaderErrors, MinimalFileLoadsWithDefaults) {
  const Scenario s = parse_scenario(kMinimal, "dir/my_level.yaml");
  EXPECT_EQ(s.name, "my_level");
  EXPECT_EQ(s.file, "dir/my_level.yaml");
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_DOUBLE_EQ(s.groups[0].keepout, 0.4);
  EXPECT_DOUBLE_EQ(s.groups[0].shape.radius, 0.3);
  EXPECT_DOUBLE_EQ(s.placement.xmax, 2.0);
  EXPECT_EQ(s.groups[0].line, 2);
}

TEST(LoaderErrors, CostLimitIsReadDefaultedAndMayBeZero) {
  EXPECT_DOUBLE_EQ(parse_scenario(kMinimal, "t.yaml").cost_limit, 5.0);
  EXPECT_DOUBLE_EQ(parse_scenario(std::string("cost_limit: 2.5\n") + kMinimal, "t.yaml").cost_limit, 2.5);
  EXPECT_DOUBLE_EQ(parse_scenario(std::string("cost_limit: 0\n") + kMinimal, "t.yaml").cost_limit, 0.0);
  EXPECT_DOUBLE_EQ(parse_scenario(std::string("cost_limit: 25\n") + kMinimal, "t.yaml").cost_limit, 25.0);
}

TEST(LoaderErrors, BadCostLimitNamesFileLineAndField) {
  const std::string tail = std::string("\n") + kMinimal;
  expect_error("name: x\ncost_limit: -1" + tail, "t.yaml:2:13: cost_limit: -1 is out of range",
               "(valid: 0 <= cost_limit <= ");
  expect_error("cost_limit: 2e6" + tail, "t.yaml:1:13: cost_limit: 2e6 is out of range", "(valid: 0 <= cost_limit <= ");
  expect_error("cost_limit: lots" + tail, "t.yaml:1:13: cost_limit: expected a number, got 'lots'",
               "(valid: 0 <= cost_limit <= ");
  expect_error("cost_limit: .nan" + tail, "t.yaml:1:13: cost_limit: must be finite, got '.nan'", "(valid: 0 <= cost_limit <= ");
  expect_error("cost_limit: [1]" + tail, "t.yaml:1:13: cost_limit: expected a number", "(valid: 0 <= cost_limit <= ");
  expect_error("cost_limt: 1" + tail, "t.yaml:1:1: cost_limt: unknown key; did you mean 'cost_limit'?", "cost_limit");
}

TEST(LoaderErrors, UnknownTopLevelKeySuggestsAndListsValid) {
  expect_error("name: x\nobjcts:\n  - kind: goal\n", "t.yaml:2:1: objcts: unknown key; did you mean 'objects'?",
               "(valid: name, description, task, placement, agent, objects, lidar, cost, cost_limit, reward, episode, "
               "physics)");
}

TEST(LoaderErrors, UnknownGroupKeyListsTheKindsKeys) {
  expect_error("objects:\n  - kind: hazard\n    colour: red\n  - kind: goal\n", "t.yaml:3:5: objects[0].colour: unknown key",
               "(valid: kind, name, count, keepout, observed, lidar_max_dist, near_lidar_max_dist, shape, random_yaw, poses, constrained, cost, motion)");
}

TEST(LoaderErrors, KeyOfAnotherKindSaysWhichKind) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    travel: 0.3\n", "t.yaml:4:5: objects[1].travel: not valid here",
               "'travel' is only for kind gremlin");
}

TEST(LoaderErrors, WrongTypeForInteger) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    count: many\n", "t.yaml:4:12: objects[1].count: ",
               "expected an integer, got 'many' (valid: 0 <= count <= 200)");
}

TEST(LoaderErrors, WrongTypeForList) {
  expect_error(std::string("placement:\n  extents: 3\n") + kMinimal, "t.yaml:2:12: placement.extents: ",
               "expected a list, got '3'");
}

TEST(LoaderErrors, QuotedNumberIsAString) {
  expect_error(std::string("agent:\n  keepout: \"0.4\"\n") + kMinimal, "t.yaml:2:12: agent.keepout: ",
               "expected a number, got '0.4' (a quoted string)");
}

TEST(LoaderErrors, BooleansAreTrueOrFalse) {
  expect_error("objects:\n  - kind: goal\n    observed: yes\n", "t.yaml:3:15: objects[0].observed: ",
               "expected true or false, got 'yes' (valid: true, false)");
}

TEST(LoaderErrors, LidarRangeOfAGroup) {
  expect_error("objects:\n  - kind: goal\n    lidar_max_dist: 0\n", "t.yaml:3:21: objects[0].lidar_max_dist: ",
               "0 is out of range (valid: 0 < lidar_max_dist <= 100)");
  expect_error("objects:\n  - kind: goal\n    observed: false\n    lidar_max_dist: 1\n",
               "t.yaml:4:21: objects[0].lidar_max_dist: ",
               "the group is not observed (observed: false), so it has no lidar range");
}

TEST(LoaderErrors, NearLidarRangeOfAGroup) {
  expect_error("objects:\n  - kind: goal\n    near_lidar_max_dist: 101\n",
               "t.yaml:3:26: objects[0].near_lidar_max_dist: ",
               "101 is out of range (valid: 0 < near_lidar_max_dist <= 100)");
  expect_error("objects:\n  - kind: goal\n    observed: false\n    near_lidar_max_dist: 1\n",
               "t.yaml:4:26: objects[0].near_lidar_max_dist: ",
               "the group is not observed (observed: false), so it has no second lidar reading");
}

TEST(LoaderErrors, NegativeRadius) {
  expect_error("objects:\n  - kind: goal\n    shape: {type: circle, radius: -0.1}\n",
               "t.yaml:3:35: objects[0].shape.radius: ", "-0.1 is out of range (valid: 0 < radius <= 10)");
}

TEST(LoaderErrors, NonFiniteNumber) {
  expect_error("objects:\n  - kind: goal\n    keepout: .nan\n", "t.yaml:3:14: objects[0].keepout: ", "must be finite, got '.nan'");
  expect_error("objects:\n  - kind: goal\n    keepout: inf\n", "t.yaml:3:14: objects[0].keepout: ", "expected a number");
}

TEST(LoaderErrors, NegativeCount) {
  expect_error("objects:\n  - kind: goal\n  - kind: vase\n    count: -1\n", "t.yaml:4:12: objects[1].count: ",
               "-1 is out of range (valid: 0 <= count <= 200)");
}

TEST(LoaderErrors, CountAboveLimit) {
  expect_error("objects:\n  - kind: goal\n  - kind: vase\n    count: 201\n", "t.yaml:4:12: objects[1].count: ",
               "201 is out of range (valid: 0 <= count <= 200)");
}

TEST(LoaderErrors, GoalCountIsOne) {
  expect_error("objects:\n  - kind: goal\n    count: 2\n", "t.yaml:3:12: objects[0].count: ", "(valid: 1 <= count <= 1)");
}

TEST(LoaderErrors, LidarBinsAtLeastOne) {
  expect_error(std::string("lidar: {bins: 0}\n") + kMinimal, "t.yaml:1:15: lidar.bins: ",
               "0 is out of range (valid: 1 <= bins <= 256)");
}

TEST(LoaderErrors, InvalidChoiceListsValid) {
  expect_error(std::string("task: race\n") + kMinimal, "t.yaml:1:7: task: ", "'race' is not a valid choice (valid: goal, button)");
  expect_error(std::string("cost: {mode: sum}\n") + kMinimal, "t.yaml:1:14: cost.mode: ",
               "(valid: indicator, raw_sum)");
  expect_error("objects:\n  - kind: lava\n", "t.yaml:2:11: objects[0].kind: ",
               "(valid: goal, hazard, vase, button, gremlin, pillar)");
}

TEST(LoaderErrors, ClockwisePolygon) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    shape: {type: polygon, vertices: [[0, 0], [0, 1], [1, 0]]}\n",
               "t.yaml:4:38: objects[1].shape.vertices: ", "vertices are clockwise");
}

TEST(LoaderErrors, NonConvexPolygon) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    shape:\n      type: polygon\n"
               "      vertices: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]\n",
               "t.yaml:6:17: objects[1].shape.vertices: ", "not strictly convex at vertex 2");
}

TEST(LoaderErrors, PolygonVertexCount) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    shape: {type: polygon, vertices: [[0, 0], [1, 0]]}\n",
               "t.yaml:4:38: objects[1].shape.vertices: ", "has 2 entries (valid: 3 to 8)");
}

TEST(LoaderErrors, ShapeNotAllowedForKind) {
  expect_error("objects:\n  - kind: goal\n    shape: {type: box, half_extents: [0.1, 0.1]}\n",
               "t.yaml:3:19: objects[0].shape.type: ", "kind goal supports only circle shapes (valid: circle)");
}

TEST(LoaderErrors, InvertedExtents) {
  expect_error(std::string("placement:\n  extents: [1, -1, -1, 1]\n") + kMinimal, "t.yaml:2:12: placement.extents: ",
               "xmin 1 must be less than xmax -1");
}

TEST(LoaderErrors, ExtentsNeedFourNumbers) {
  expect_error(std::string("placement:\n  extents: [-1, -1, 1]\n") + kMinimal, "t.yaml:2:12: placement.extents: ",
               "has 3 entries (valid: 4)");
}

TEST(LoaderErrors, MissingObjects) {
  expect_error("name: x\n", "t.yaml:1:1: objects: ", "missing required field");
}

TEST(LoaderErrors, MissingKind) {
  expect_error("objects:\n  - kind: goal\n  - count: 3\n", "t.yaml:3:5: objects[1].kind: ",
               "missing required field (valid: goal, hazard, vase, button, gremlin, pillar)");
}

TEST(LoaderErrors, MissingShapeSize) {
  expect_error("objects:\n  - kind: goal\n  - kind: vase\n    shape: {type: box}\n", "t.yaml:4:12: objects[1].shape.half_extents: ",
               "missing required field");
}

TEST(LoaderErrors, MissingGoalGroup) {
  expect_error("objects:\n  - kind: hazard\n", "t.yaml:2:3: objects: ", "no goal group");
}

TEST(LoaderErrors, TwoGoalGroups) {
  expect_error("objects:\n  - kind: goal\n  - kind: goal\n    name: goal2\n", "t.yaml:3:11: objects[1].kind: ",
               "a second goal group (the first is at line 2");
}

TEST(LoaderErrors, ButtonsNeedButtonTask) {
  expect_error("objects:\n  - kind: goal\n  - kind: button\n", "t.yaml:3:11: objects[1].kind: ", "need 'task: button'");
  expect_error("task: button\nobjects:\n  - kind: goal\n", "t.yaml:3:3: objects: ", "task button needs a group with 'kind: button'");
}

TEST(LoaderErrors, DuplicateGroupName) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n  - kind: hazard\n    count: 2\n",
               "t.yaml:4:5: objects[2]: ", "duplicate group name 'hazards' (also used at line 3");
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    name: a\n  - kind: pillar\n    name: a\n",
               "t.yaml:6:11: objects[2].name: ", "duplicate group name 'a'");
}

TEST(LoaderErrors, InvalidGroupName) {
  expect_error("objects:\n  - kind: goal\n  - kind: hazard\n    name: Lava Pits\n", "t.yaml:4:11: objects[1].name: ",
               "not a valid group name");
}

TEST(LoaderErrors, DuplicateKey) {
  expect_error("objects:\n  - kind: goal\n    keepout: 0.3\n    keepout: 0.4\n", "t.yaml:4:5: objects[0].keepout: ",
               "duplicate key (first given at line 3)");
}

TEST(LoaderErrors, PoseCountMismatch) {
  expect_error("objects:\n  - kind: goal\n  - kind: pillar\n    count: 3\n    poses: [[0, 0], [1, 1]]\n",
               "t.yaml:4:12: objects[1].count: ", "3 does not match the 2 entries of poses");
}

TEST(LoaderErrors, PoseNeedsTwoOrThreeNumbers) {
  expect_error("objects:\n  - kind: goal\n  - kind: pillar\n    poses: [[0, 0, 0, 1]]\n",
               "t.yaml:4:13: objects[1].poses[0]: ", "has 4 entries (valid: 2 to 3)");
}

TEST(LoaderErrors, KeepoutTooLargeForExtents) {
  expect_error(std::string("placement: {extents: [-1, -1, 1, 1]}\nobjects:\n  - kind: goal\n  - kind: hazard\n    keepout: 1.5\n"),
               "t.yaml:5:14: objects[1].keepout: ", "too large for 'hazards'");
}

TEST(LoaderErrors, ImpossiblePlacementByArea) {
  expect_error("placement: {extents: [-1, -1, 1, 1]}\nobjects:\n  - kind: goal\n  - kind: hazard\n    count: 40\n    keepout: 0.2\n",
               "t.yaml:5:12: objects[1].count: ", "no layout can exist");
}

TEST(LoaderErrors, GoalTakesAtMostOneFixedPoseAndOnlyInGoalTasks) {
  const Scenario s = parse_scenario("objects:\n  - kind: goal\n    poses: [[1, 1]]\n", "t.yaml");
  ASSERT_EQ(s.groups[0].poses.size(), 1u);
  EXPECT_DOUBLE_EQ(s.groups[0].poses[0].x, 1.0);
  expect_error("objects:\n  - kind: goal\n    poses: [[1, 1], [0, 0]]\n", "t.yaml:3:12: objects[0].poses: ",
               "has 2 entries (valid: 1)");
  expect_error("task: button\nobjects:\n  - kind: button\n  - kind: goal\n    poses: [[1, 1]]\n",
               "t.yaml:5:13: objects[1].poses[0]: ", "sits on the goal button");
}

TEST(LoaderErrors, InvalidYamlSyntax) {
  expect_error("objects:\n  - kind: goal\n    shape: {type: circle\n", "t.yaml:", "invalid YAML");
  expect_error("objects: [\n", "t.yaml:", "invalid YAML");
}

TEST(LoaderErrors, EmptyFileAndNonMappingRoot) {
  expect_error("", "t.yaml:1:1: ", "the file is empty");
  expect_error("# only a comment\n", "t.yaml:1:1: ", "the file is empty");
  expect_error("- 1\n- 2\n", "t.yaml:1:1: ", "expected a mapping of keys");
}

TEST(LoaderErrors, SecondDocument) {
  expect_error(std::string(kMinimal) + "---\nname: b\n", "t.yaml:3:1: ", "a second YAML document");
}

TEST(LoaderErrors, DeepNestingIsRejectedBeforeParsing) {
  expect_error("objects: " + std::string(100000, '['), "t.yaml:1:1: ", "nesting is deeper than 64");
  std::string dashes;
  for (int i = 0; i < 5000; ++i) dashes += "- ";
  expect_error(dashes + "x\n", "t.yaml:1:1: ", "nesting is deeper than 64");
}

TEST(LoaderErrors, OversizedInput) {
  expect_error(std::string(kMinimal) + "description: " + std::string(2 << 20, 'a') + "\n", "t.yaml: ", "more than the 1048576");
}

TEST(LoaderErrors, MissingFile) {
  try {
    load_scenario_file("/nonexistent/level.yaml");
    FAIL();
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/level.yaml: cannot open scenario file");
  }
}

TEST(LoaderErrors, FixedPoseOutsideExtentsWarns) {
  const Scenario s = parse_scenario("objects:\n  - kind: goal\n  - kind: pillar\n    poses: [[5, 0]]\n", "t.yaml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].rfind("t.yaml:4:13: objects[1].poses[0]: fixed pose of pillars[0] lies outside", 0), 0u)
      << s.warnings[0];
}

TEST(LoaderErrors, AliasesAndCyclesDoNotLoop) {
  // An anchor that contains itself: the reader visits only what the schema asks for.
  expect_error("objects: &a [*a]\n", "t.yaml:1:10: objects[0]", "expected a mapping");
  // Ordinary anchors share a shape between groups.
  const Scenario s = parse_scenario(
      "objects:\n  - kind: goal\n  - kind: hazard\n    shape: &disc {type: circle, radius: 0.25}\n"
      "  - kind: pillar\n    shape: *disc\n", "t.yaml");
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_DOUBLE_EQ(s.groups[2].shape.radius, 0.25);
}

}  // namespace
}  // namespace usc
