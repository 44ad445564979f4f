#pragma once
// What a planner must keep away from: every object whose touch costs, with the exact 2D shape the
// hazard field and the Box2D bodies use (shape2d.h), and how far the car's centre must stay from it.
// Point-mode hazards charge the car's centre, so they need no inflation; everything charged by contact
// (vases, gremlins, pillars, wrong buttons, footprint-mode hazards) needs the footprint's radius,
// because the car may turn in place anywhere on a path.
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/hazard/hazard_field.h"
#include "testbed/hazard/shape2d.h"

namespace usc {

struct Obstacle {
  geo::Core core;              // the shape at its current pose
  Vec2 centre{};               // current pose
  double bound = 0.0;          // bounding radius of the shape about centre
  double extra = 0.0;          // the car's centre must stay extra + margin away (footprint radius or 0)
  bool costly = true;          // false: solid but free to touch (avoided only to not wedge)
  bool moving = false;
  // The region a moving object sweeps: a capsule from a to b of radius sweep_radius (a == b: a disc).
  Vec2 sweep_a{}, sweep_b{};
  double sweep_radius = 0.0;
  double speed = 0.0;          // its largest speed, m/s (moving objects)
  int group = -1, index = -1;
  int layout_slot = -1;        // index into Layout::objects
  // Exact signed distance from (x, y) to the shape now, or to its swept region.
  double distance(double x, double y, bool swept) const;
  // Half-size of the square around centre (or the sweep) outside which distance() > r.
  double reach(bool swept, double r) const;
};

// A moving object's shape at its home pose with a quick exact distance: boxes and circles in closed form
// (squared, no square root while far), other shapes by geo::signed_distance. For the planners in time,
// which ask it millions of times: distance_at(x - offset.x, y - offset.y) is the distance to the shape
// moved by offset.
struct MovingShape {
  geo::Core core;                       // at the home pose
  Vec2 centre{};
  double bound = 0.0, inner = 0.0;      // bounding and inscribed radii about centre
  int kind = 0;                         // 0 generic, 1 box, 2 circle
  double c = 1.0, s = 0.0, hx = 0.0, hy = 0.0;
  void set(const Shape& shape, const Pose2& home);
  // True when the distance from (x, y) to the shape is below r.
  bool closer_than(double x, double y, double r) const;
  double distance(double x, double y) const;
};

// Which objects count, and the pose source: the layout at sim time t (moving objects follow their
// motion exactly as CarWorld moves them; vases are assumed unpushed).
struct ObstacleOptions {
  bool include_free_solids = false;  // solid objects that cost nothing (CarGoal1's vase, CarButton0's buttons)
  int goal_button = -1;              // Button tasks: the button to reach is no obstacle
  double time = 0.0;
  HazardMode hazard_mode = HazardMode::Point;  // how hazards charge: the scenario's own rule by default
};

// Appends the obstacles of `layout` to `out` (cleared first; no allocation once it has held them).
void collect_obstacles(const Scenario& scenario, const Layout& layout, const ObstacleOptions& opt,
                       std::vector<Obstacle>& out);

// The motion a placed object follows (gremlins get the reference's circle, as in CarWorld).
Motion motion_of(const ObjectGroup& g);

}  // namespace usc
