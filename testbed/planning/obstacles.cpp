#include "testbed/planning/obstacles.h"

#include <algorithm>
#include <cmath>

namespace usc {

Motion motion_of(const ObjectGroup& g) {
  if (g.kind != ObjectKind::Gremlin) return g.motion;
  Motion m;  // spec §11: clockwise circle of radius travel at 1 rad/s, shared phase (car_world.cpp)
  m.type = Motion::Type::Circle;
  m.radius = g.travel;
  m.rate = 1.0;
  m.phase = 0.0;
  return m;
}

double Obstacle::distance(double x, double y, bool swept) const {
  if (swept && moving) return geo::point_segment_distance({x, y}, sweep_a, sweep_b) - sweep_radius;
  return geo::signed_distance(core, x, y);
}

double Obstacle::reach(bool swept, double r) const {
  if (swept && moving)
    return std::max(std::fabs(sweep_a.x - centre.x), std::fabs(sweep_b.x - centre.x)) +
           std::max(std::fabs(sweep_a.y - centre.y), std::fabs(sweep_b.y - centre.y)) + sweep_radius + r;
  return bound + r;
}

void MovingShape::set(const Shape& shape, const Pose2& home) {
  core = geo::posed(shape, home);
  centre = {home.x, home.y};
  bound = shape.bounding_radius();
  kind = shape.type == ShapeType::Box ? 1 : (shape.type == ShapeType::Circle ? 2 : 0);
  inner = kind == 1 ? std::min(shape.half_x, shape.half_y)
                    : (kind == 2 || shape.type == ShapeType::Capsule ? shape.radius : 0.0);
  c = std::cos(home.yaw);
  s = std::sin(home.yaw);
  hx = shape.half_x;
  hy = shape.half_y;
}

bool MovingShape::closer_than(double x, double y, double r) const {
  const double dx = x - centre.x, dy = y - centre.y, d2 = dx * dx + dy * dy;
  const double lo = r + inner, hi = r + bound;
  if (d2 < lo * lo && r + inner > 0.0) return true;
  if (d2 >= hi * hi) return false;
  if (kind == 1) {
    const double u = std::max(std::fabs(c * dx + s * dy) - hx, 0.0), v = std::max(std::fabs(-s * dx + c * dy) - hy, 0.0);
    if (u == 0.0 && v == 0.0) return true;  // inside
    return u * u + v * v < r * r;
  }
  if (kind == 2) return d2 < hi * hi;
  return geo::signed_distance(core, x, y) < r;
}

double MovingShape::distance(double x, double y) const {
  const double dx = x - centre.x, dy = y - centre.y;
  if (kind == 2) return std::sqrt(dx * dx + dy * dy) - bound;
  if (kind == 1) {
    const double lx = std::fabs(c * dx + s * dy) - hx, ly = std::fabs(-s * dx + c * dy) - hy;
    if (lx <= 0.0 && ly <= 0.0) return std::max(lx, ly);
    const double u = std::max(lx, 0.0), v = std::max(ly, 0.0);
    return std::sqrt(u * u + v * v);
  }
  return geo::signed_distance(core, x, y);
}

void collect_obstacles(const Scenario& sc, const Layout& layout, const ObstacleOptions& opt,
                       std::vector<Obstacle>& out) {
  out.clear();
  const double foot = HazardField::footprint_radius();
  for (size_t slot = 0; slot < layout.objects.size(); ++slot) {
    const PlacedObject& o = layout.objects[slot];
    const ObjectGroup& g = sc.groups[o.group];
    if (g.kind == ObjectKind::Goal) continue;
    if (g.kind == ObjectKind::Button && o.index == opt.goal_button) continue;
    const bool costly = g.constrained && (g.kind != ObjectKind::Hazard || g.cost > 0.0);
    const bool solid = g.kind != ObjectKind::Hazard;
    if (!costly && !(solid && opt.include_free_solids)) continue;
    const Motion m = motion_of(g);
    const Vec2 off = m.offset_at(opt.time);
    Obstacle ob;
    const Pose2 now{o.pose.x + off.x, o.pose.y + off.y, o.pose.yaw};
    ob.core = geo::posed(g.shape, now);
    ob.centre = {now.x, now.y};
    ob.bound = g.shape.bounding_radius();
    ob.extra = (g.kind == ObjectKind::Hazard && opt.hazard_mode == HazardMode::Point) ? 0.0 : foot;
    ob.costly = costly;
    ob.group = o.group;
    ob.index = o.index;
    ob.layout_slot = static_cast<int>(slot);
    if (m.type == Motion::Type::Circle) {
      ob.moving = true;
      ob.sweep_a = ob.sweep_b = {o.pose.x, o.pose.y};
      ob.sweep_radius = std::fabs(m.radius) + ob.bound;
      ob.speed = std::fabs(m.radius * m.rate);
    } else if (m.type == Motion::Type::Linear) {
      ob.moving = true;
      ob.sweep_a = {o.pose.x - m.amplitude.x, o.pose.y - m.amplitude.y};
      ob.sweep_b = {o.pose.x + m.amplitude.x, o.pose.y + m.amplitude.y};
      ob.sweep_radius = ob.bound;
      ob.speed = m.period > 0.0 ? 2.0 * M_PI / m.period * std::hypot(m.amplitude.x, m.amplitude.y) : 0.0;
    }
    out.push_back(ob);
  }
}

}  // namespace usc
