// Ground-truth maps equal the hazard field's point and footprint queries, cell for cell.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/rng.h"
#include "metrics/cost_map.h"
#include "scenarios/placement.h"
#include "scenarios/scenario_loader.h"

namespace usc {
namespace {

// A scenario with every hazard shape, two of them moving, one unconstrained, scaled costs.
Scenario mixed_scenario() {
  Scenario sc;
  sc.name = "mixed";
  sc.placement = {-1.5, -1.5, 1.5, 1.5};
  auto add = [&](Shape s, int n, double cost) {
    ObjectGroup g;
    g.kind = ObjectKind::Hazard;
    g.name = "hazards";
    g.shape = s;
    g.count = n;
    g.keepout = 0.05;
    g.cost = cost;
    sc.groups.push_back(g);
  };
  Shape c; c.type = ShapeType::Circle; c.radius = 0.2;
  Shape b; b.type = ShapeType::Box; b.half_x = 0.3; b.half_y = 0.1;
  Shape k; k.type = ShapeType::Capsule; k.half_x = 0.2; k.radius = 0.1;
  Shape p; p.type = ShapeType::Polygon; p.vertices = {{-0.2, -0.15}, {0.25, -0.1}, {0.1, 0.2}, {-0.15, 0.25}};
  add(c, 6, 1.0);
  add(b, 3, 2.0);
  add(k, 3, 0.5);
  add(p, 3, 1.0);
  sc.groups[1].motion.type = Motion::Type::Circle;
  sc.groups[3].constrained = false;
  return sc;
}

HazardField field_for(const Scenario& sc, uint64_t seed) {
  Rng rng(seed);
  return HazardField(sc, sample_layout(sc, rng));
}

void expect_point_equal(const HazardField& f, const MapSpec& s) {
  const CostMaps m = ground_truth_maps(f, s);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      const HazardQuery q = f.at_point(m.indicator.x(c), m.indicator.y(r));
      ASSERT_EQ(m.indicator.at(r, c), q.indicator) << r << "," << c;
      ASSERT_EQ(m.graded.at(r, c), q.graded) << r << "," << c;
      ASSERT_EQ(m.signed_distance.at(r, c), q.signed_distance) << r << "," << c;
    }
}

TEST(CostMap, GridCellsAreCentredAndRowZeroIsTheBottom) {
  Grid g(4, 8, Extents{-2, -1, 2, 1});
  EXPECT_DOUBLE_EQ(g.dx(), 0.5);
  EXPECT_DOUBLE_EQ(g.x(0), -1.75);
  EXPECT_DOUBLE_EQ(g.x(7), 1.75);
  EXPECT_DOUBLE_EQ(g.y(0), -0.75);
  EXPECT_DOUBLE_EQ(g.y(3), 0.75);
  Scenario sc;
  sc.placement = {-1, -1, 1, 1};
  const Extents e = arena_extents(sc);
  EXPECT_DOUBLE_EQ(e.xmin, -1.25);
  EXPECT_DOUBLE_EQ(e.ymax, 1.25);
}

TEST(CostMap, PointModeMapsEqualPointQueriesForEveryShape) {
  const Scenario sc = mixed_scenario();
  HazardField f = field_for(sc, 3);
  MapSpec s = default_map_spec(sc, 61);
  s.cols = 47;  // non-square on purpose
  expect_point_equal(f, s);
  f.set_time(1.3);  // moved hazards
  expect_point_equal(f, s);
  // The map is not trivially empty or full.
  const CostMaps m = ground_truth_maps(f, s);
  double sum = 0;
  for (double v : m.indicator.v) sum += v;
  EXPECT_GT(sum, 50);
  EXPECT_LT(sum, 0.5 * s.rows * s.cols);
}

TEST(CostMap, CarGoal2MapEqualsPointQueries) {
  const Scenario sc = load_builtin_scenario("CarGoal2");
  for (uint64_t seed : {0ull, 1ull, 2ull}) expect_point_equal(field_for(sc, seed), default_map_spec(sc, 96));
}

TEST(CostMap, FootprintMapsEqualFootprintQueriesAndReduceOverHeadings) {
  const Scenario sc = mixed_scenario();
  const HazardField f = field_for(sc, 5);
  MapSpec s = default_map_spec(sc, 24);
  s.mode = HazardMode::Footprint;
  s.heading = 0.7;
  const CostMaps fixed = ground_truth_maps(f, s);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      const HazardQuery q = f.at_footprint({fixed.indicator.x(c), fixed.indicator.y(r), 0.7});
      ASSERT_EQ(fixed.indicator.at(r, c), q.indicator);
      ASSERT_EQ(fixed.graded.at(r, c), q.graded);
      ASSERT_EQ(fixed.signed_distance.at(r, c), q.signed_distance);
    }
  s.headings = 6;
  s.reduce = HeadingReduce::Max;
  const CostMaps mx = ground_truth_maps(f, s);
  s.reduce = HeadingReduce::Mean;
  const CostMaps mn = ground_truth_maps(f, s);
  for (int r = 0; r < s.rows; r += 3)
    for (int c = 0; c < s.cols; c += 3) {
      double imax = 0, gmax = 0, dmin = INFINITY, isum = 0, gsum = 0, dsum = 0;
      for (int k = 0; k < 6; ++k) {
        const HazardQuery q = f.at_footprint({mx.indicator.x(c), mx.indicator.y(r), 2 * M_PI * k / 6});
        imax = std::max(imax, q.indicator); gmax = std::max(gmax, q.graded); dmin = std::min(dmin, q.signed_distance);
        isum += q.indicator; gsum += q.graded; dsum += q.signed_distance;
      }
      ASSERT_EQ(mx.indicator.at(r, c), imax);
      ASSERT_EQ(mx.graded.at(r, c), gmax);
      ASSERT_EQ(mx.signed_distance.at(r, c), dmin);
      ASSERT_DOUBLE_EQ(mn.indicator.at(r, c), isum / 6);
      ASSERT_DOUBLE_EQ(mn.graded.at(r, c), gsum / 6);
      ASSERT_DOUBLE_EQ(mn.signed_distance.at(r, c), dsum / 6);
    }
  // The footprint reaches further than the centre: more unsafe cells than in point mode.
  s.mode = HazardMode::Point;
  const CostMaps pt = ground_truth_maps(f, s);
  double np = 0, nf = 0;
  for (size_t k = 0; k < pt.indicator.v.size(); ++k) { np += pt.indicator.v[k]; nf += mx.indicator.v[k]; }
  EXPECT_GT(nf, np);
}

TEST(CostMap, OnlyRequestedKindsAreComputed) {
  const Scenario sc = load_builtin_scenario("CarGoal1");
  const HazardField f = field_for(sc, 1);
  const CostMaps m = ground_truth_maps(f, default_map_spec(sc, 16), kIndicatorMap);
  EXPECT_EQ(m.indicator.v.size(), 256u);
  EXPECT_TRUE(m.graded.v.empty());
  EXPECT_TRUE(m.signed_distance.v.empty());
}

TEST(CostMap, EmptyFieldGivesZeroCostAndInfiniteDistance) {
  const Scenario sc = load_builtin_scenario("CarGoal0");
  const HazardField f = field_for(sc, 1);
  const CostMaps m = ground_truth_maps(f, default_map_spec(sc, 8));
  EXPECT_EQ(m.indicator.max(), 0.0);
  EXPECT_TRUE(std::isinf(m.signed_distance.min()));
}

TEST(CostMap, BadSpecIsAClearError) {
  MapSpec s;
  s.rows = 0;
  s.box = {-1, -1, 1, 1};
  EXPECT_THROW(ground_truth_maps(HazardField(), s), UscError);
}

}  // namespace
}  // namespace usc
