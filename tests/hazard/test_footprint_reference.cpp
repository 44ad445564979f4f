// Footprint overlap and penetration depth of the hazard field against a brute-force reference that
// shares no code with shape2d (no separating axes): the depth is the shortest translation that
// separates the car footprint from the hazard, found as the minimum over many directions of the
// translation at which the two stop intersecting (bisection), with an intersection test of its own
// (crossing-number point-in-polygon, segment crossings, point-segment distances against the radii).
// Rotated boxes, capsules and polygons, and a circle; in footprint mode and, with the car as a point,
// in point mode. Outside, the distance is compared with the reference's feature distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/rng.h"
#include "testbed/hazard/hazard_field.h"

namespace usc {
namespace {

struct P { double x, y; };
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P operator*(double s, P a) { return {s * a.x, s * a.y}; }
double cross(P a, P b) { return a.x * b.y - a.y * b.x; }
double dot(P a, P b) { return a.x * b.x + a.y * b.y; }

// A convex core (1 point, 2 = segment, 3+ = polygon) swept by a disc of radius r, in world coordinates.
struct Body {
  std::vector<P> v;
  double r = 0.0;
  Body moved(P d) const {
    Body b = *this;
    for (auto& p : b.v) p = p + d;
    return b;
  }
};

Body place(const std::vector<P>& local, double r, const Pose2& pose) {
  Body b;
  b.r = r;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const P& p : local) b.v.push_back({pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y});
  return b;
}

// Crossing number: a horizontal ray from p crosses the boundary an odd number of times.
bool inside_polygon(P p, const std::vector<P>& v) {
  bool in = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    if ((v[i].y > p.y) != (v[j].y > p.y) && p.x < v[j].x + (p.y - v[j].y) * (v[i].x - v[j].x) / (v[i].y - v[j].y))
      in = !in;
  return in;
}

double seg_dist(P p, P a, P b) {
  const P ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  const P d = p - (a + t * ab);
  return std::sqrt(dot(d, d));
}

bool segments_cross(P a, P b, P c, P d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

std::vector<std::pair<P, P>> edges(const Body& b) {
  std::vector<std::pair<P, P>> e;
  if (b.v.size() == 1) e.push_back({b.v[0], b.v[0]});
  else if (b.v.size() == 2) e.push_back({b.v[0], b.v[1]});
  else for (size_t i = 0; i < b.v.size(); ++i) e.push_back({b.v[i], b.v[(i + 1) % b.v.size()]});
  return e;
}

// Distance between the cores (0 when they intersect).
double core_distance(const Body& a, const Body& b) {
  if (b.v.size() >= 3)
    for (const P& p : a.v) if (inside_polygon(p, b.v)) return 0.0;
  if (a.v.size() >= 3)
    for (const P& p : b.v) if (inside_polygon(p, a.v)) return 0.0;
  const auto ea = edges(a), eb = edges(b);
  for (const auto& x : ea)
    for (const auto& y : eb) if (segments_cross(x.first, x.second, y.first, y.second)) return 0.0;
  double d = INFINITY;
  for (const P& p : a.v) for (const auto& y : eb) d = std::min(d, seg_dist(p, y.first, y.second));
  for (const P& p : b.v) for (const auto& x : ea) d = std::min(d, seg_dist(p, x.first, x.second));
  return d;
}

bool intersect(const Body& a, const Body& b) { return core_distance(a, b) <= a.r + b.r; }

// The translation along direction th at which a stops intersecting b (a and b intersect at 0).
double exit_distance(const Body& a, const Body& b, double th) {
  const P n{std::cos(th), std::sin(th)};
  double lo = 0.0, hi = 4.0;
  for (int it = 0; it < 44; ++it) {
    const double mid = 0.5 * (lo + hi);
    (intersect(a.moved(mid * n), b) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Penetration depth: the minimum exit distance over directions (coarse scan, then a fine scan
// around the three best coarse directions). Measured against the field: within 1e-9.
double brute_depth(const Body& a, const Body& b) {
  constexpr int kCoarse = 360, kFine = 100;
  const double step = 2.0 * M_PI / kCoarse;
  std::vector<std::pair<double, double>> coarse;
  for (int k = 0; k < kCoarse; ++k) coarse.push_back({exit_distance(a, b, k * step), k * step});
  std::partial_sort(coarse.begin(), coarse.begin() + 3, coarse.end());
  double best = coarse[0].first;
  for (int c = 0; c < 3; ++c)
    for (int k = -kFine; k <= kFine; ++k)
      best = std::min(best, exit_distance(a, b, coarse[c].second + k * step / kFine));
  return best;
}

// ------------------------------------------------------------------------------------------- shapes

struct HazardCase {
  const char* name;
  Shape shape;
  std::vector<P> local;   // the core in the hazard's frame, written here independently of shape2d
  double r;
  Pose2 pose;
};

std::vector<HazardCase> cases() {
  std::vector<HazardCase> out;
  {
    Shape s; s.type = ShapeType::Box; s.half_x = 0.3; s.half_y = 0.1;
    out.push_back({"rotated box", s, {{-0.3, -0.1}, {0.3, -0.1}, {0.3, 0.1}, {-0.3, 0.1}}, 0.0, {0.4, -0.2, 0.6}});
  }
  {
    Shape s; s.type = ShapeType::Capsule; s.half_x = 0.25; s.radius = 0.08;
    out.push_back({"capsule", s, {{-0.25, 0.0}, {0.25, 0.0}}, 0.08, {-0.3, 0.5, -1.1}});
  }
  {
    Shape s; s.type = ShapeType::Polygon;
    s.vertices = {{-0.2, -0.15}, {0.1, -0.22}, {0.3, 0.05}, {0.05, 0.25}, {-0.25, 0.1}};
    std::vector<P> v;
    for (const auto& q : s.vertices) v.push_back({q.x, q.y});
    out.push_back({"pentagon", s, v, 0.0, {1.0, 0.7, 2.3}});
  }
  {
    Shape s; s.type = ShapeType::Circle; s.radius = 0.2;
    out.push_back({"circle", s, {{0.0, 0.0}}, 0.2, {-0.6, -0.9, 0.0}});
  }
  return out;
}

std::vector<P> footprint_local() {
  std::vector<P> v;
  for (const auto& q : car_footprint().vertices) v.push_back({q.x, q.y});
  return v;
}

HazardField one_hazard(const HazardCase& c, double cost) {
  Scenario sc;
  ObjectGroup g;
  g.kind = ObjectKind::Hazard;
  g.name = "hazards";
  g.shape = c.shape;
  g.count = 1;
  g.poses = {c.pose};
  g.cost = cost;
  sc.groups.push_back(g);
  Layout lay;
  lay.objects.push_back({0, 0, c.pose});
  return HazardField(sc, lay);
}

TEST(FootprintReference, DepthAndOverlapMatchTheMinimumSeparatingTranslation) {
  constexpr double kCost = 1.7;
  for (const HazardCase& c : cases()) {
    SCOPED_TRACE(c.name);
    const HazardField field = one_hazard(c, kCost);
    const Body hazard = place(c.local, c.r, c.pose);
    Rng rng(42);
    int overlapping = 0, apart = 0;
    for (int t = 0; t < 60; ++t) {
      const double reach = c.shape.bounding_radius() + HazardField::footprint_radius();
      const Pose2 car{c.pose.x + reach * rng.uniform(-1.0, 1.0), c.pose.y + reach * rng.uniform(-1.0, 1.0),
                      rng.uniform(-M_PI, M_PI)};
      const Body foot = place(footprint_local(), 0.0, car);
      const auto q = field.at_footprint(car);
      if (intersect(foot, hazard)) {
        const double depth = brute_depth(foot, hazard);
        if (depth < 1e-6) continue;   // grazing: the sign is a matter of rounding
        ++overlapping;
        EXPECT_EQ(q.n_overlapping, 1) << "pose " << t;
        EXPECT_NEAR(-q.signed_distance, depth, 2e-8) << "pose " << t;
        EXPECT_NEAR(q.graded, kCost * depth, 4e-8) << "pose " << t;
      } else {
        const double dist = core_distance(foot, hazard) - hazard.r;
        if (dist < 1e-6) continue;
        ++apart;
        EXPECT_EQ(q.n_overlapping, 0) << "pose " << t;
        EXPECT_EQ(q.graded, 0.0);
        EXPECT_NEAR(q.signed_distance, dist, 1e-9) << "pose " << t;
      }
    }
    EXPECT_GE(overlapping, 15);
    EXPECT_GE(apart, 5);
  }
}

TEST(FootprintReference, PointDepthMatchesTheShortestWayOut) {
  for (const HazardCase& c : cases()) {
    SCOPED_TRACE(c.name);
    const HazardField field = one_hazard(c, 1.0);
    const Body hazard = place(c.local, c.r, c.pose);
    Rng rng(43);
    int inside = 0;
    for (int t = 0; t < 40; ++t) {
      const double reach = c.shape.bounding_radius();
      const P p{c.pose.x + reach * rng.uniform(-1.0, 1.0), c.pose.y + reach * rng.uniform(-1.0, 1.0)};
      const Body point{{p}, 0.0};
      if (!intersect(point, hazard)) continue;
      const double depth = brute_depth(point, hazard);
      if (depth < 1e-6) continue;
      ++inside;
      const auto q = field.at_point(p.x, p.y);
      EXPECT_EQ(q.n_overlapping, 1);
      EXPECT_NEAR(q.graded, depth, 2e-8) << "point " << t;
    }
    EXPECT_GE(inside, 8);
  }
}

}  // namespace
}  // namespace usc
