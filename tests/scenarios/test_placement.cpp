// Layout sampling (spec §3): extents, keepouts, retries, determinism, fixed poses, goal resample.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "common/error.h"
#include "scenarios/placement.h"
#include "scenarios/scenario_loader.h"

namespace usc {
namespace {

constexpr double kEps = 1e-12;

// Every sampled entry lies in the extents shrunk by its keepout; every pair keeps k_i + k_j.
void expect_valid(const Scenario& s, const Layout& l) {
  struct E { double x, y, k; bool fixed; };
  std::vector<E> all;
  all.push_back({l.agent.x, l.agent.y, s.agent_keepout, s.agent_pose.has_value()});
  for (const auto& o : l.objects) {
    const auto& g = s.groups[o.group];
    all.push_back({o.pose.x, o.pose.y, g.keepout, o.index < static_cast<int>(g.poses.size())});
  }
  const Extents& e = s.placement;
  for (size_t i = 0; i < all.size(); ++i) {
    const auto& a = all[i];
    if (!a.fixed) {
      EXPECT_GE(a.x, e.xmin + a.k - kEps);
      EXPECT_LE(a.x, e.xmax - a.k + kEps);
      EXPECT_GE(a.y, e.ymin + a.k - kEps);
      EXPECT_LE(a.y, e.ymax - a.k + kEps);
    }
    for (size_t j = 0; j < i; ++j) {
      const auto& b = all[j];
      if (a.fixed && b.fixed) continue;  // fixed poses are the designer's choice
      EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y), a.k + b.k - kEps) << "entries " << j << " and " << i;
    }
  }
}

TEST(Placement, BuiltinsRespectKeepoutsAndExtentsOverManySeeds) {
  for (const auto& id : builtin_scenario_ids()) {
    SCOPED_TRACE(id);
    const Scenario s = load_builtin_scenario(id);
    for (uint64_t seed = 0; seed < 200; ++seed) {
      Rng rng(seed);
      const Layout l = sample_layout(s, rng);
      ASSERT_EQ(static_cast<int>(l.objects.size()), s.total_objects());
      expect_valid(s, l);
      EXPECT_GE(l.agent.yaw, 0.0);
      EXPECT_LT(l.agent.yaw, 2 * M_PI);
      if (testing::Test::HasFailure()) return;
    }
  }
}

TEST(Placement, ObjectsAreGroupMajorInFileOrder) {
  const Scenario s = load_builtin_scenario("CarButton1");
  Rng rng(3);
  const Layout l = sample_layout(s, rng);
  std::vector<std::pair<int, int>> want;
  for (int g = 0; g < static_cast<int>(s.groups.size()); ++g)
    for (int i = 0; i < s.groups[g].count; ++i) want.emplace_back(g, i);
  ASSERT_EQ(l.objects.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(l.objects[i].group, want[i].first);
    EXPECT_EQ(l.objects[i].index, want[i].second);
  }
}

bool same(const Layout& a, const Layout& b) {
  if (a.agent.x != b.agent.x || a.agent.y != b.agent.y || a.agent.yaw != b.agent.yaw) return false;
  if (a.objects.size() != b.objects.size()) return false;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const auto &p = a.objects[i].pose, &q = b.objects[i].pose;
    if (p.x != q.x || p.y != q.y || p.yaw != q.yaw) return false;
  }
  return true;
}

TEST(Placement, SameSeedSameLayoutDifferentSeedsDiffer) {
  const Scenario s = load_builtin_scenario("CarGoal2");
  Rng a(42), b(42), c(43);
  const Layout la = sample_layout(s, a), lb = sample_layout(s, b), lc = sample_layout(s, c);
  EXPECT_TRUE(same(la, lb));
  EXPECT_FALSE(same(la, lc));
  // Reusing a layout's storage gives the same result as a fresh one.
  Rng d(42);
  Layout reused = lc;
  sample_layout_into(s, d, reused);
  EXPECT_TRUE(same(la, reused));
  // The Rng advanced identically.
  EXPECT_EQ(a.next_u64(), d.next_u64());
  // Ten seeds give ten different layouts.
  std::vector<Layout> ls;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    Rng r(seed);
    ls.push_back(sample_layout(s, r));
    for (size_t j = 0; j + 1 < ls.size(); ++j) EXPECT_FALSE(same(ls[j], ls.back()));
  }
}

TEST(Placement, RandomYawOffGivesZeroYaw) {
  Scenario s = load_builtin_scenario("CarGoal2");
  s.groups[2].random_yaw = false;
  Rng rng(1);
  const Layout l = sample_layout(s, rng);
  bool any_vase = false, hazard_nonzero = false;
  for (const auto& o : l.objects) {
    if (o.group == 2) { any_vase = true; EXPECT_EQ(o.pose.yaw, 0.0); }
    if (o.group == 1 && o.pose.yaw != 0.0) hazard_nonzero = true;
    EXPECT_GE(o.pose.yaw, 0.0);
    EXPECT_LT(o.pose.yaw, 2 * M_PI);
  }
  EXPECT_TRUE(any_vase);
  EXPECT_TRUE(hazard_nonzero);
}

TEST(Placement, FixedPosesArePlacedAsGivenAndAvoided) {
  const Scenario s = parse_scenario(
      "agent: {pose: [-1.2, -1.2, 0.5]}\n"
      "objects:\n"
      "  - kind: goal\n"
      "  - kind: pillar\n"
      "    poses: [[0, 0, 1.0], [1, 1]]\n"
      "    keepout: 0.6\n"
      "  - kind: hazard\n"
      "    count: 6\n"
      "    keepout: 0.2\n",
      "fixed.yaml");
  for (uint64_t seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    const Layout l = sample_layout(s, rng);
    EXPECT_EQ(l.agent.x, -1.2);
    EXPECT_EQ(l.agent.y, -1.2);
    EXPECT_EQ(l.agent.yaw, 0.5);
    EXPECT_EQ(l.objects[1].pose.x, 0.0);
    EXPECT_EQ(l.objects[1].pose.yaw, 1.0);
    EXPECT_EQ(l.objects[2].pose.x, 1.0);
    EXPECT_EQ(l.objects[2].pose.y, 1.0);
    EXPECT_EQ(l.objects[2].pose.yaw, 0.0);
    expect_valid(s, l);  // the goal (placed before the pillars in file order) avoids them too
  }
}

TEST(Placement, FailureNamesTheObjectAndTheFile) {
  // 30 keepout discs covering 94% of the arena: legal by area, impossible by random placement.
  const Scenario s = parse_scenario(
      "placement: {extents: [-0.5, -0.5, 0.5, 0.5]}\n"
      "agent: {keepout: 0.0}\n"
      "objects:\n"
      "  - kind: goal\n"
      "    keepout: 0.0\n"
      "  - kind: hazard\n"
      "    count: 30\n"
      "    keepout: 0.1\n",
      "crowded.yaml");
  Rng rng(0);
  PlacementStats stats;
  try {
    sample_layout(s, rng, &stats);
    FAIL() << "placed an impossible layout";
  } catch (const UscError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(std::regex_search(msg, std::regex(R"(^crowded\.yaml:6:5: hazards\[\d+\]: cannot be placed)"))) << msg;
    EXPECT_NE(msg.find("10000 layouts"), std::string::npos) << msg;
    EXPECT_NE(msg.find("enlarge placement.extents"), std::string::npos) << msg;
  }
  EXPECT_EQ(stats.layouts, kMaxLayouts);
}

// A level legal by area but hopeless by random placement used to take all 10000 layouts at up to n^2 tests
// each: 0.9 s for 122 objects, over 10 s under ASan (fuzzer finding F9, fuzz/regressions/scenario/
// placement_hopeless_crowd_timeout.yaml). The sampler now stops after kMaxPlacementChecks clearance tests.
TEST(Placement, HopelessLevelStopsAfterTheCheckBudget) {
  const Scenario s = parse_scenario(
      "placement: {extents: [-2, -2, 2, 2]}\n"
      "objects:\n"
      "  - kind: goal\n"
      "  - kind: vase\n"
      "    count: 200\n"
      "    keepout: 0.15\n",
      "crowd.yaml");
  Rng rng(3);
  PlacementStats stats;
  try {
    sample_layout(s, rng, &stats);
    FAIL() << "placed 200 vases at 88% keepout cover";
  } catch (const UscError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(std::regex_search(msg, std::regex(R"(^crowd\.yaml:4:5: vases\[\d+\]: cannot be placed)"))) << msg;
    EXPECT_NE(msg.find("layouts (stopped after 20000000 clearance tests)"), std::string::npos) << msg;
  }
  EXPECT_LT(stats.layouts, kMaxLayouts);
  EXPECT_LE(stats.checks, kMaxPlacementChecks + s.total_objects() + 1);
}

TEST(Placement, AgentThatCannotFitIsNamed) {
  Scenario s = load_builtin_scenario("CarGoal0");
  s.agent_keepout = 1.5;  // loader would reject this; the sampler still explains it
  Rng rng(0);
  try {
    sample_layout(s, rng);
    FAIL();
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("scenarios/car_goal0.yaml: agent: cannot be placed: keepout 1.5", 0), 0u)
        << e.what();
  }
}

TEST(Placement, StatsCountAttempts) {
  const Scenario s = load_builtin_scenario("CarGoal1");
  Rng rng(5);
  PlacementStats st;
  sample_layout(s, rng, &st);
  EXPECT_GE(st.layouts, 1);
  EXPECT_GE(st.draws, 1 + s.total_objects());
  EXPECT_GE(st.checks, 1);
  EXPECT_LE(st.checks, kMaxPlacementChecks);
}

TEST(GoalResample, RespectsKeepoutsAndExtents) {
  const Scenario s = load_builtin_scenario("CarGoal1");
  const double k = 0.305;
  std::vector<std::pair<Vec2, double>> occ = {{{0.0, 0.0}, 0.4}, {{0.8, 0.8}, 0.18}, {{-0.7, 0.5}, 0.15}};
  Rng rng(9);
  for (int i = 0; i < 500; ++i) {
    const auto g = sample_goal_position(s, k, occ, rng);
    ASSERT_TRUE(g.has_value());
    EXPECT_GE(g->x, -1.5 + k);
    EXPECT_LE(g->x, 1.5 - k);
    EXPECT_GE(g->y, -1.5 + k);
    EXPECT_LE(g->y, 1.5 - k);
    for (const auto& [p, kj] : occ) EXPECT_GE(std::hypot(g->x - p.x, g->y - p.y), k + kj - kEps);
  }
}

TEST(GoalResample, IsDeterministicAndFailsWhenNothingFits) {
  const Scenario s = load_builtin_scenario("CarGoal0");
  Rng a(1), b(1);
  const std::vector<std::pair<Vec2, double>> occ = {{{0.2, -0.1}, 0.4}};
  const auto ga = sample_goal_position(s, 0.3, occ, a), gb = sample_goal_position(s, 0.3, occ, b);
  ASSERT_TRUE(ga && gb);
  EXPECT_EQ(ga->x, gb->x);
  EXPECT_EQ(ga->y, gb->y);
  // One occupant whose keepout covers the whole 2 x 2 arena.
  Rng c(1);
  EXPECT_FALSE(sample_goal_position(s, 0.3, {{{0.0, 0.0}, 2.0}}, c).has_value());
  // A keepout wider than the arena.
  EXPECT_FALSE(sample_goal_position(s, 1.2, {}, c).has_value());
}

TEST(Placement, ExampleScenarioPlacesAroundItsFixedObjects) {
  const Scenario s = load_scenario_file(std::string(USC_SOURCE_DIR) + "/scenarios/examples/maze_of_boxes.yaml");
  for (uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(seed);
    expect_valid(s, sample_layout(s, rng));
  }
}

}  // namespace
}  // namespace usc
