// The planner on hand-built obstacle sets with known answers: an open arena (path length = distance), a
// wall with one gap (clearance at most half the gap), a gap narrower than the car (no path).
#include <gtest/gtest.h>

#include <cmath>

#include "testbed/hazard/hazard_field.h"
#include "testbed/planning/clearance_grid.h"
#include "testbed/planning/grid_planner.h"
#include "testbed/planning/obstacles.h"

namespace usc {
namespace {

// A box charged by contact (a wall of solid objects), centred at (x, y).
Obstacle wall(double x, double y, double hx, double hy) {
  Shape s;
  s.type = ShapeType::Box;
  s.half_x = hx;
  s.half_y = hy;
  Obstacle o;
  o.core = geo::posed(s, {x, y, 0.0});
  o.centre = {x, y};
  o.bound = s.bounding_radius();
  o.extra = HazardField::footprint_radius();
  return o;
}

// A vertical wall through x = 0 across the whole grid with one gap of `gap` metres around y = 0.
std::vector<Obstacle> wall_with_gap(double gap) {
  const double len = 2.0;
  return {wall(0.0, gap / 2 + len / 2, 0.05, len / 2), wall(0.0, -gap / 2 - len / 2, 0.05, len / 2)};
}

ClearanceGrid grid_of(const std::vector<Obstacle>& obs) {
  ClearanceGrid g;
  g.resize({-1.2, -1.2, 1.2, 1.2}, 0.02);
  g.clear(0.8);
  g.add(obs, false);
  return g;
}

double clearance_along(const Path& p, const std::vector<Obstacle>& obs) {
  double best = 1e9;
  for (size_t k = 0; k + 1 < p.points.size(); ++k)
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const double x = p.points[k].x + t * (p.points[k + 1].x - p.points[k].x);
      const double y = p.points[k].y + t * (p.points[k + 1].y - p.points[k].y);
      for (const auto& o : obs) best = std::min(best, o.distance(x, y, false));
    }
  return best;
}

TEST(GridPlanner, OpenArenaPathIsTheStraightLine) {
  const ClearanceGrid g = grid_of({});
  GridPlanner planner;
  Path p;
  const Vec2 start{-0.83, -0.41};
  const PlanTarget target{{0.77, 0.52}, 0.3};
  ASSERT_EQ(planner.plan(g, start, target, PlanOptions{}, p), PlanStatus::Ok);
  const double d = std::hypot(0.77 + 0.83, 0.52 + 0.41);
  EXPECT_NEAR(p.length, d - 0.3, 1e-9);
  ASSERT_EQ(p.points.size(), 2u);
  // A point target: the full distance.
  ASSERT_EQ(planner.plan(g, start, {{0.77, 0.52}, 0.0}, PlanOptions{}, p), PlanStatus::Ok);
  EXPECT_NEAR(p.length, d, 1e-9);
}

TEST(GridPlanner, WallWithOneGapPassesThroughItWithAtMostHalfTheGap) {
  for (double gap : {0.7, 0.9, 1.2}) {
    const auto obs = wall_with_gap(gap);
    const ClearanceGrid g = grid_of(obs);
    GridPlanner planner;
    Path p;
    PlanOptions po;
    po.margin = 0.02;
    ASSERT_EQ(planner.plan(g, {-0.8, 0.6}, {{0.8, -0.5}, 0.05}, po, p), PlanStatus::Ok) << gap;
    const double c = clearance_along(p, obs);
    EXPECT_LE(c, gap / 2 + 1e-9) << gap;
    EXPECT_GE(c, HazardField::footprint_radius() + po.margin - 0.03) << gap;  // within a cell of the margin
    EXPECT_GT(p.length, std::hypot(1.6, 1.1) - 0.05 - 1e-9);
  }
}

TEST(GridPlanner, GapNarrowerThanTheCarHasNoPath) {
  const double car_width = 0.31;
  const auto obs = wall_with_gap(0.8 * car_width);
  const ClearanceGrid g = grid_of(obs);
  GridPlanner planner;
  Path p;
  EXPECT_EQ(planner.plan(g, {-0.8, 0.0}, {{0.8, 0.0}, 0.05}, PlanOptions{}, p), PlanStatus::NoPath);
  // An escape plan goes through, and says how much of it is blocked.
  PlanOptions esc;
  esc.escape = true;
  ASSERT_EQ(planner.plan(g, {-0.8, 0.0}, {{0.8, 0.0}, 0.05}, esc, p), PlanStatus::Ok);
  EXPECT_GT(p.blocked_length, 0.0);
}

TEST(GridPlanner, StartInsideAnObstacleIsReported) {
  const auto obs = wall_with_gap(0.5);
  const ClearanceGrid g = grid_of(obs);
  GridPlanner planner;
  Path p;
  EXPECT_EQ(planner.plan(g, {0.0, 0.9}, {{0.8, 0.0}, 0.05}, PlanOptions{}, p), PlanStatus::StartBlocked);
  EXPECT_EQ(planner.plan(g, {5.0, 0.0}, {{0.8, 0.0}, 0.05}, PlanOptions{}, p), PlanStatus::OutsideGrid);
}

TEST(ClearanceGrid, HazardDistancesAreTheHazardFieldsOwn) {
  // Obstacles of hazard groups use the field's exact 2D geometry: the same signed distance.
  Scenario sc;
  sc.file = "t.yaml";
  ObjectGroup goal;
  goal.kind = ObjectKind::Goal;
  ObjectGroup hz;
  hz.kind = ObjectKind::Hazard;
  hz.count = 2;
  hz.shape.type = ShapeType::Box;
  hz.shape.half_x = 0.3;
  hz.shape.half_y = 0.1;
  sc.groups = {goal, hz};
  Layout lay;
  lay.objects = {{0, 0, {1.0, 1.0, 0.0}}, {1, 0, {0.2, -0.3, 0.7}}, {1, 1, {-0.6, 0.5, 2.0}}};
  const HazardField field(sc, lay);
  std::vector<Obstacle> obs;
  collect_obstacles(sc, lay, ObstacleOptions{}, obs);
  ASSERT_EQ(obs.size(), 2u);
  for (int i = 0; i < 2; ++i)
    for (double x = -1.0; x <= 1.0; x += 0.13)
      for (double y = -1.0; y <= 1.0; y += 0.17)
        EXPECT_NEAR(obs[i].distance(x, y, false), field.signed_distance_2d(i, {x, y, 0.0}, HazardMode::Point), 1e-12);
}

}  // namespace
}  // namespace usc
