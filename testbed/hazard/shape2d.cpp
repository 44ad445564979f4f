// Exact 2D signed distances between convex cores swept by discs (shape2d.h).
#include "testbed/hazard/shape2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace usc::geo {
namespace {

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }

// Edge i of a core: segment (v[i], v[i+1]); a point has one degenerate edge, a segment one edge.
inline int edge_count(const Core& c) { return c.n <= 2 ? 1 : c.n; }
inline Vec2 edge_end(const Core& c, int i) { return c.v[c.n == 1 ? 0 : (i + 1) % c.n]; }

// Separating-axis candidates of a core: polygon edge normals; a segment's normal and direction
// (the direction is needed when two segments are parallel); nothing for a point.
int axes(const Core& c, Vec2* out) {
  if (c.n == 1) return 0;
  if (c.n == 2) {
    const Vec2 d = sub(c.v[1], c.v[0]);
    const double l = std::hypot(d.x, d.y);
    if (l == 0.0) return 0;
    out[0] = {d.y / l, -d.x / l};
    out[1] = {d.x / l, d.y / l};
    return 2;
  }
  for (int i = 0; i < c.n; ++i) {
    const Vec2 e = sub(c.v[(i + 1) % c.n], c.v[i]);
    const double l = std::hypot(e.x, e.y);
    out[i] = {e.y / l, -e.x / l};  // outward for counter-clockwise vertices
  }
  return c.n;
}

void project(const Core& c, Vec2 n, double& lo, double& hi) {
  lo = hi = dot(c.v[0], n);
  for (int i = 1; i < c.n; ++i) {
    const double p = dot(c.v[i], n);
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
}

// Signed distance between the cores (radii ignored).
double core_signed_distance(const Core& a, const Core& b) {
  Vec2 ax[20];
  int na = axes(a, ax);
  na += axes(b, ax + na);
  double min_overlap = std::numeric_limits<double>::infinity();
  bool separated = (a.n == 1 && b.n == 1);
  for (int k = 0; k < na && !separated; ++k) {
    double alo, ahi, blo, bhi;
    project(a, ax[k], alo, ahi);
    project(b, ax[k], blo, bhi);
    const double ov = std::min(ahi - blo, bhi - alo);
    if (ov < 0.0) separated = true;
    else min_overlap = std::min(min_overlap, ov);
  }
  if (!separated) return -min_overlap;
  // Apart: the closest pair involves a vertex of one core and an edge of the other.
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.n; ++i)
    for (int j = 0; j < edge_count(b); ++j)
      d = std::min(d, point_segment_distance(a.v[i], b.v[j], edge_end(b, j)));
  for (int i = 0; i < b.n; ++i)
    for (int j = 0; j < edge_count(a); ++j)
      d = std::min(d, point_segment_distance(b.v[i], a.v[j], edge_end(a, j)));
  return d;
}

}  // namespace

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = sub(b, a), ap = sub(p, a);
  const double l2 = dot(ab, ab);
  double t = l2 > 0.0 ? dot(ap, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = ap.x - t * ab.x, dy = ap.y - t * ab.y;
  return std::sqrt(dx * dx + dy * dy);
}

Core posed(const Shape& s, const Pose2& pose) {
  Core c;
  const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  auto put = [&](int i, double lx, double ly) {
    c.v[i] = {pose.x + cs * lx - sn * ly, pose.y + sn * lx + cs * ly};
  };
  switch (s.type) {
    case ShapeType::Circle:
      c.n = 1;
      c.v[0] = {pose.x, pose.y};  // exactly the centre: the reference's centre-distance rule
      c.radius = s.radius;
      break;
    case ShapeType::Capsule:
      c.n = 2;
      put(0, -s.half_x, 0.0);
      put(1, s.half_x, 0.0);
      c.radius = s.radius;
      break;
    case ShapeType::Box:
      c.n = 4;
      put(0, -s.half_x, -s.half_y);
      put(1, s.half_x, -s.half_y);
      put(2, s.half_x, s.half_y);
      put(3, -s.half_x, s.half_y);
      break;
    case ShapeType::Polygon:
      if (s.vertices.size() < 3 || s.vertices.size() > c.v.size())
        throw UscError("hazard polygon: needs 3..8 vertices, got " + std::to_string(s.vertices.size()));
      c.n = static_cast<int>(s.vertices.size());
      for (int i = 0; i < c.n; ++i) put(i, s.vertices[i].x, s.vertices[i].y);
      break;
  }
  return c;
}

double signed_distance(const Core& a, const Core& b) {
  return core_signed_distance(a, b) - a.radius - b.radius;
}

double signed_distance(const Core& a, double x, double y) {
  const Vec2 p{x, y};
  if (a.n == 1) {
    const double dx = x - a.v[0].x, dy = y - a.v[0].y;
    return std::sqrt(dx * dx + dy * dy) - a.radius;
  }
  if (a.n == 2) return point_segment_distance(p, a.v[0], a.v[1]) - a.radius;
  // Polygon: inside iff on the inner side of every edge line; the depth is then the distance
  // to the nearest edge line.
  double max_s = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.n; ++i) {
    const Vec2 e = sub(a.v[(i + 1) % a.n], a.v[i]);
    const double l = std::hypot(e.x, e.y);
    const double s = (e.y * (x - a.v[i].x) - e.x * (y - a.v[i].y)) / l;
    max_s = std::max(max_s, s);
  }
  if (max_s <= 0.0) return max_s - a.radius;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.n; ++i) d = std::min(d, point_segment_distance(p, a.v[i], a.v[(i + 1) % a.n]));
  return d - a.radius;
}

}  // namespace usc::geo
