// The hazard field against analytic geometry: FCL distances, the reference's centre-distance
// rule, footprint penetration depth, moving hazards, and the two broad phases agreeing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/rng.h"
#include "testbed/hazard/hazard_field.h"
#include "testbed/hazard/shape2d.h"

namespace usc {
namespace {

Shape circle(double r) { Shape s; s.type = ShapeType::Circle; s.radius = r; return s; }
Shape box(double hx, double hy) { Shape s; s.type = ShapeType::Box; s.half_x = hx; s.half_y = hy; return s; }
Shape capsule(double half_len, double r) {
  Shape s; s.type = ShapeType::Capsule; s.half_x = half_len; s.radius = r; return s;
}
Shape triangle() {
  Shape s; s.type = ShapeType::Polygon; s.vertices = {{-0.2, -0.15}, {0.25, -0.1}, {0.0, 0.3}}; return s;
}

// One hazard group per (shape, poses) entry, laid out at the given poses.
struct Built { Scenario sc; Layout lay; };
Built build(const std::vector<std::pair<Shape, std::vector<Pose2>>>& groups, double cost = 1.0) {
  Built b;
  for (const auto& [shape, poses] : groups) {
    ObjectGroup g;
    g.kind = ObjectKind::Hazard;
    g.name = "hazards";
    g.shape = shape;
    g.count = static_cast<int>(poses.size());
    g.poses = poses;
    g.cost = cost;
    b.sc.groups.push_back(g);
    for (int i = 0; i < g.count; ++i)
      b.lay.objects.push_back({static_cast<int>(b.sc.groups.size()) - 1, i, poses[i]});
  }
  return b;
}

// Box distance in the box frame, written independently of shape2d.
double box_sd(double lx, double ly, double hx, double hy) {
  const double ox = std::abs(lx) - hx, oy = std::abs(ly) - hy;
  if (ox <= 0 && oy <= 0) return std::max(ox, oy);
  return std::hypot(std::max(ox, 0.0), std::max(oy, 0.0));
}

TEST(HazardField, EmptyFieldHasNoCostAndInfiniteDistance) {
  HazardField f;
  const auto q = f.at_point(0.3, -0.2);
  EXPECT_EQ(f.size(), 0);
  EXPECT_EQ(q.nearest, -1);
  EXPECT_TRUE(std::isinf(q.signed_distance));
  EXPECT_EQ(q.indicator, 0.0);
  EXPECT_EQ(q.graded, 0.0);
}

TEST(HazardField, FclCircleDistanceMatchesAnalyticTo1e9) {
  auto b = build({{circle(0.2), {{0.3, -0.4, 1.1}}}});
  HazardField f(b.sc, b.lay);
  Rng rng(7);
  for (int k = 0; k < 2000; ++k) {
    const double x = rng.uniform(-2, 2), y = rng.uniform(-2, 2);
    const double d = std::sqrt((x - 0.3) * (x - 0.3) + (y + 0.4) * (y + 0.4));
    EXPECT_NEAR(f.signed_distance_to(0, x, y), d - 0.2, 1e-9);
    EXPECT_NEAR(f.at_point(x, y).signed_distance, d - 0.2, 1e-9);
  }
}

TEST(HazardField, FclBoxDistanceMatchesAnalyticTo1e9) {
  const Pose2 p{-0.5, 0.2, 0.7};
  auto b = build({{box(0.3, 0.12), {p}}});
  HazardField f(b.sc, b.lay);
  Rng rng(8);
  int inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const double x = rng.uniform(-1.5, 0.5), y = rng.uniform(-0.8, 1.2);
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    const double lx = c * (x - p.x) + s * (y - p.y), ly = -s * (x - p.x) + c * (y - p.y);
    const double want = box_sd(lx, ly, 0.3, 0.12);
    inside += want < 0;
    const auto q = f.at_point(x, y);
    EXPECT_NEAR(q.signed_distance, want, 1e-9);
    EXPECT_EQ(q.indicator, want < 0 ? 1.0 : 0.0);
    if (want < 0) { EXPECT_NEAR(q.graded, -want, 1e-12); }
  }
  EXPECT_GT(inside, 20);  // the sample really covers the inside
}

TEST(HazardField, CapsuleAndPolygonDistancesMatchExact2D) {
  const Pose2 pc{0.4, 0.4, -0.5}, pt{-0.6, -0.5, 2.0};
  auto b = build({{capsule(0.25, 0.1), {pc}}, {triangle(), {pt}}});
  HazardField f(b.sc, b.lay);
  Rng rng(9);
  for (int k = 0; k < 1000; ++k) {
    const double x = rng.uniform(-1.5, 1.5), y = rng.uniform(-1.5, 1.5);
    // Capsule: distance to the posed segment minus the radius.
    const double c = std::cos(pc.yaw), s = std::sin(pc.yaw);
    const double ax = pc.x - 0.25 * c, ay = pc.y - 0.25 * s, bx = pc.x + 0.25 * c, by = pc.y + 0.25 * s;
    const double t = std::clamp(((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / (0.25 * 0.25 * 4), 0.0, 1.0);
    const double dcap = std::hypot(x - ax - t * (bx - ax), y - ay - t * (by - ay)) - 0.1;
    EXPECT_NEAR(f.signed_distance_to(0, x, y), dcap, 1e-9);
    // Polygon: FCL's GJK on a Convex prism; inside comes from the exact 2D depth.
    const double dpoly = f.signed_distance_to(1, x, y);
    const auto q = f.at_point(x, y);
    EXPECT_NEAR(q.signed_distance, std::min(dcap, dpoly), 1e-12);
  }
  // Polygon vertices and an edge midpoint are on the boundary; the centroid is inside.
  const double c = std::cos(pt.yaw), s = std::sin(pt.yaw);
  auto world = [&](double lx, double ly) { return Vec2{pt.x + c * lx - s * ly, pt.y + s * lx + c * ly}; };
  const Vec2 far = world(0.25 + 0.3, -0.1);  // beyond the vertex (0.25, -0.1) along +x
  EXPECT_NEAR(f.signed_distance_to(1, far.x, far.y), 0.3, 1e-9);
  const Vec2 cen = world(0.05 / 3, 0.05 / 3);
  EXPECT_LT(f.signed_distance_to(1, cen.x, cen.y), 0.0);
}

TEST(HazardField, PolygonFclDistanceIsCloseToExact) {
  // GJK (libccd) on the Convex prism, outside only, against the exact 2D distance.
  auto b = build({{triangle(), {{0.1, -0.2, 0.4}}}});
  HazardField f(b.sc, b.lay);
  Shape t = triangle();
  Rng rng(10);
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    const double x = rng.uniform(-1.5, 1.5), y = rng.uniform(-1.5, 1.5);
    const double c = std::cos(0.4), s = std::sin(0.4);
    std::vector<Vec2> v;
    for (auto p : t.vertices) v.push_back({0.1 + c * p.x - s * p.y, -0.2 + s * p.x + c * p.y});
    double d = 1e9;
    bool in = true;
    for (int i = 0; i < 3; ++i) {
      const Vec2 a = v[i], e{v[(i + 1) % 3].x - a.x, v[(i + 1) % 3].y - a.y};
      in = in && (e.x * (y - a.y) - e.y * (x - a.x)) > 0;
      const double tt = std::clamp(((x - a.x) * e.x + (y - a.y) * e.y) / (e.x * e.x + e.y * e.y), 0.0, 1.0);
      d = std::min(d, std::hypot(x - a.x - tt * e.x, y - a.y - tt * e.y));
    }
    if (in) continue;
    worst = std::max(worst, std::abs(f.signed_distance_to(0, x, y) - d));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(HazardField, FootprintFclDistanceMatchesExact2DForEveryShape) {
  // Outside: FCL's GJK between the footprint box and each prism; inside: exact 2D SAT depth.
  const Shape shapes[] = {circle(0.2), box(0.25, 0.1), capsule(0.2, 0.1), triangle()};
  Rng rng(13);
  for (const Shape& sh : shapes) {
    const Pose2 hp{0.1, -0.1, 0.8};
    auto b = build({{sh, {hp}}});
    HazardField f(b.sc, b.lay);
    const geo::Core hc = geo::posed(sh, hp);
    double worst = 0;
    int outside = 0, inside = 0;
    for (int k = 0; k < 400; ++k) {
      const Pose2 car{rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(0, 6.28)};
      const double want = geo::signed_distance(geo::posed(car_footprint(), car), hc);
      const double got = f.at_footprint(car).signed_distance;
      if (want < 0) { ++inside; ASSERT_EQ(got, want); continue; }
      ++outside;
      worst = std::max(worst, std::abs(got - want));
    }
    EXPECT_GT(inside, 10);
    EXPECT_GT(outside, 100);
    EXPECT_LT(worst, 1e-9) << static_cast<int>(sh.type);
    std::printf("footprint FCL vs exact 2D, shape %d: worst outside error %.3g\n", static_cast<int>(sh.type), worst);
  }
}

TEST(HazardField, CentreDistanceRuleIsStrictAtTheBoundary) {
  // 0.25 and 0.125 are exact binary fractions, so d == r exactly on the boundary.
  auto b = build({{circle(0.25), {{0.125, 0.0, 0.0}}}});
  HazardField f(b.sc, b.lay);
  const auto on = f.at_point(0.375, 0.0);
  EXPECT_EQ(on.n_overlapping, 0);
  EXPECT_EQ(on.indicator, 0.0);
  EXPECT_EQ(on.graded, 0.0);
  EXPECT_EQ(on.signed_distance, 0.0);
  const auto in = f.at_point(std::nextafter(0.375, 0.0), 0.0);
  EXPECT_EQ(in.n_overlapping, 1);
  EXPECT_EQ(in.indicator, 1.0);
  EXPECT_GT(in.graded, 0.0);
  EXPECT_LT(in.graded, 1e-15);
  const auto centre = f.at_point(0.125, 0.0);
  EXPECT_EQ(centre.graded, 0.25);
  EXPECT_EQ(centre.signed_distance, -0.25);
}

TEST(HazardField, GradedCostReproducesReferenceFormulaExactly) {
  // Overlapping circles of the reference size (spec §9.1): sum of cost * (r - d) over d < r.
  std::vector<Pose2> poses = {{0, 0, 0}, {0.15, 0.05, 0}, {-0.1, 0.12, 0}, {1.0, 1.0, 0}};
  auto b = build({{circle(0.2), poses}}, 1.5);
  HazardField f(b.sc, b.lay);
  Rng rng(11);
  for (int k = 0; k < 3000; ++k) {
    const double x = rng.uniform(-0.5, 1.3), y = rng.uniform(-0.5, 1.3);
    double graded = 0;
    int n = 0;
    for (const auto& p : poses) {
      const double d = std::sqrt((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y));
      if (d < 0.2) { graded += 1.5 * (0.2 - d); ++n; }
    }
    const auto q = f.at_point(x, y);
    ASSERT_EQ(q.n_overlapping, n);
    ASSERT_EQ(q.graded, graded);  // bit-identical: same operations in the same order
    ASSERT_EQ(q.indicator, n > 0 ? 1.0 : 0.0);
  }
}

TEST(HazardField, UnconstrainedHazardsGiveDistanceButNoCost) {
  auto b = build({{circle(0.2), {{0, 0, 0}}}});
  b.sc.groups[0].constrained = false;
  HazardField f(b.sc, b.lay);
  const auto q = f.at_point(0.05, 0);
  EXPECT_EQ(q.n_overlapping, 0);
  EXPECT_EQ(q.indicator, 0.0);
  EXPECT_NEAR(q.signed_distance, -0.15, 1e-15);
  EXPECT_EQ(q.nearest, 0);
}

TEST(HazardField, FootprintDepthAgainstCircle) {
  // Car footprint (spec §10.2): x in [-0.16, 0.175], y in [-0.155, 0.155] in the heading frame.
  const Pose2 car{0.2, -0.3, 0.9};
  const double c = std::cos(car.yaw), s = std::sin(car.yaw);
  auto to_world = [&](double lx, double ly) { return Pose2{car.x + c * lx - s * ly, car.y + s * lx + c * ly, 0}; };
  struct Case { double lx, ly, want; };
  const double r = 0.2;
  const Case cases[] = {
      {0.175 + 0.5, 0.0, 0.5 - r},                             // ahead, apart
      {0.175 + 0.1, 0.0, 0.1 - r},                             // ahead, overlapping by 0.1
      {0.175 + 0.1, 0.155 + 0.1, std::hypot(0.1, 0.1) - r},    // corner region
      {0.0, 0.0, -(0.155 + r)},                                // centre inside: depth r + distance to side
      {0.1, 0.0, -(0.075 + r)},                                // nearer the front bumper
      {-0.16 - 0.25, 0.0, 0.05},                               // behind, apart
  };
  for (const auto& k : cases) {
    auto b = build({{circle(r), {to_world(k.lx, k.ly)}}});
    HazardField f(b.sc, b.lay);
    const auto q = f.at_footprint(car);
    EXPECT_NEAR(q.signed_distance, k.want, 1e-6) << k.lx << "," << k.ly;
    if (k.want < 0) {
      EXPECT_EQ(q.n_overlapping, 1);
      EXPECT_NEAR(q.graded, -k.want, 1e-12);
      EXPECT_NEAR(q.signed_distance, k.want, 1e-12);  // inside depth is exact 2D geometry
    } else {
      EXPECT_EQ(q.n_overlapping, 0);
    }
  }
}

TEST(HazardField, FootprintDepthAgainstBoxIsSatOverlap) {
  // A box hazard straddling the front bumper, both axis-aligned: overlap 0.05 along x.
  auto b = build({{box(0.1, 0.5), {{0.175 + 0.05, 0.0, 0.0}}}});
  HazardField f(b.sc, b.lay);
  const auto q = f.at_footprint({0.0, 0.0, 0.0});
  EXPECT_EQ(q.n_overlapping, 1);
  EXPECT_NEAR(q.graded, 0.05, 1e-12);
  // Point mode at the car centre: the box is 0.125 ahead.
  EXPECT_NEAR(f.at_point(0.0, 0.0).signed_distance, 0.125, 1e-9);
  EXPECT_NEAR(f.at_footprint({-0.3, 0.0, 0.0}).signed_distance, 0.25, 1e-6);
}

TEST(HazardField, MovingHazardFollowsItsMotion) {
  auto b = build({{circle(0.2), {{0.5, 0.5, 0.0}}}});
  b.sc.groups[0].motion.type = Motion::Type::Circle;
  b.sc.groups[0].motion.radius = 0.35;
  b.sc.groups[0].motion.rate = 1.0;
  HazardField f(b.sc, b.lay);
  EXPECT_TRUE(f.moving());
  for (double t : {0.0, 0.4, 1.3, 2.9}) {
    f.set_time(t);
    const Vec2 off = b.sc.groups[0].motion.offset_at(t);
    const Pose2 p = f.pose(0);
    EXPECT_DOUBLE_EQ(p.x, 0.5 + off.x);
    EXPECT_DOUBLE_EQ(p.y, 0.5 + off.y);
    EXPECT_EQ(f.at_point(p.x + 0.19, p.y).indicator, 1.0);
    EXPECT_EQ(f.at_point(p.x + 0.21, p.y).indicator, 0.0);
    EXPECT_NEAR(f.at_point(p.x, p.y + 1.0).signed_distance, 0.8, 1e-9);
  }
  // At t = 0 the offset is +y (spec §11 convention): the old centre is 0.35 below the hazard.
  f.set_time(0.0);
  EXPECT_NEAR(f.at_point(0.5, 0.5).signed_distance, 0.35 - 0.2, 1e-9);
}

TEST(HazardField, TreeAndLinearBroadPhasesAgree) {
  Rng rng(12);
  std::vector<Pose2> pc, pb, pk, pt;
  for (int i = 0; i < 20; ++i) pc.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 6.28)});
  for (int i = 0; i < 15; ++i) pb.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 6.28)});
  for (int i = 0; i < 15; ++i) pk.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 6.28)});
  for (int i = 0; i < 10; ++i) pt.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 6.28)});
  auto b = build({{circle(0.2), pc}, {box(0.2, 0.1), pb}, {capsule(0.2, 0.08), pk}, {triangle(), pt}});
  b.sc.groups[1].motion.type = Motion::Type::Linear;
  b.sc.groups[1].motion.amplitude = {0.3, -0.2};
  HazardField lin(b.sc, b.lay), tree(b.sc, b.lay);
  lin.set_broad_phase(HazardField::BroadPhase::Linear);
  tree.set_broad_phase(HazardField::BroadPhase::Tree);
  for (double t : {0.0, 1.7}) {
    lin.set_time(t);
    tree.set_time(t);
    for (int k = 0; k < 1500; ++k) {
      const Pose2 p{rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5), rng.uniform(0, 6.28)};
      for (HazardMode m : {HazardMode::Point, HazardMode::Footprint}) {
        const auto a = lin.at(p, m), c = tree.at(p, m);
        ASSERT_EQ(a.n_overlapping, c.n_overlapping);
        ASSERT_EQ(a.graded, c.graded);
        ASSERT_EQ(a.nearest, c.nearest);
        ASSERT_NEAR(a.signed_distance, c.signed_distance, 1e-12);
        std::vector<int> oa, oc;
        lin.overlapping(p, m, oa);
        tree.overlapping(p, m, oc);
        ASSERT_EQ(oa, oc);
        ASSERT_EQ(static_cast<int>(oa.size()), a.n_overlapping);
      }
    }
  }
}

}  // namespace
}  // namespace usc
