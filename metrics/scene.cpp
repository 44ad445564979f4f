// Scenes for the pictures (scene.h).
#include "metrics/scene.h"

#include <cmath>

#include "testbed/car/car_env.h"

namespace usc {
namespace {

SceneObject make_object(const Scenario& sc, const PlacedObject& o) {
  const ObjectGroup& g = sc.groups.at(o.group);
  SceneObject s;
  s.kind = g.kind;
  s.group = o.group;
  s.index = o.index;
  s.pose = o.pose;
  s.centre = {o.pose.x, o.pose.y};
  s.shape = g.shape;
  s.constrained = g.constrained;
  s.moving = g.kind == ObjectKind::Gremlin || g.motion.type != Motion::Type::None;
  s.travel = g.kind == ObjectKind::Gremlin ? g.travel : 0.0;
  return s;
}

}  // namespace

Scene scene_from_layout(const Scenario& sc, const Layout& lay) {
  Scene s;
  s.name = sc.name;
  s.placement = sc.placement;
  s.agent = lay.agent;
  for (const auto& o : lay.objects) {
    SceneObject so = make_object(sc, o);
    const ObjectGroup& g = sc.groups[o.group];
    // Poses at sim time 0: gremlins at (0, travel) from their centre (spec §11), moving
    // hazards/pillars at their motion's offset.
    if (g.kind == ObjectKind::Gremlin) {
      so.pose.y += g.travel;
    } else if (g.motion.type != Motion::Type::None) {
      const Vec2 off = g.motion.offset_at(0.0);
      so.pose.x += off.x;
      so.pose.y += off.y;
    }
    if (g.kind == ObjectKind::Goal) {
      s.goal = Vec2{o.pose.x, o.pose.y};
      s.goal_radius = g.shape.radius;
    }
    s.objects.push_back(so);
  }
  // Button tasks: the env moves the goal onto a chosen button at reset; a bare layout has none.
  if (sc.task == Task::Button) s.goal.reset();
  return s;
}

Scene scene_from_env(const CarEnv& env) {
  const Scenario& sc = env.scenario();
  Scene s;
  s.name = sc.name;
  s.placement = sc.placement;
  s.agent = env.car_pose();
  const auto cur = env.current_objects();
  const auto& base = env.layout().objects;
  for (size_t k = 0; k < cur.size(); ++k) {
    SceneObject so = make_object(sc, cur[k]);
    if (k < base.size()) so.centre = {base[k].pose.x, base[k].pose.y};
    if (so.kind == ObjectKind::Goal) s.goal_radius = so.shape.radius;
    s.objects.push_back(so);
  }
  s.goal = env.goal();
  if (sc.task == Task::Button) s.goal_button = env.goal_button();
  return s;
}

}  // namespace usc
