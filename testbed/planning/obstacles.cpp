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
