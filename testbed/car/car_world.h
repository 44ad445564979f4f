#pragma once
// The Box2D side of a car level: a zero-gravity, top-down world holding the car and the solid
// objects (vases, buttons, gremlins, pillars). Hazards and the goal are pure areas: they get
// sensor fixtures only when the ray-cast lidar needs to see them.
#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/car/car_dynamics.h"

namespace usc {

class CarWorld {
 public:
  CarWorld(const Scenario& scenario, const Layout& layout, const CarParams& params = {});
  ~CarWorld();
  CarWorld(const CarWorld&) = delete;
  CarWorld& operator=(const CarWorld&) = delete;

  // Advances one env step (dt seconds in `substeps` substeps) holding the wheel commands.
  void step(double u_left, double u_right, double dt, int substeps);
  double time() const { return time_; }

  Pose2 car_pose() const;
  Vec2 car_velocity() const;            // world frame, chassis centre
  double car_yaw_rate() const;
  // Velocity of a point given in the heading frame of the car, in the heading frame.
  Vec2 car_point_velocity_local(double x, double y) const;

  // Current pose of object `index` of group `group`; layout pose for bodiless objects
  // (hazards, the goal), moved by their motion.
  Pose2 object_pose(int group, int index) const;
  double object_speed(int group, int index) const;  // linear speed (0 for static objects)
  // Touching contacts between the car and objects of `group` after the last step, and for one object.
  int contacts_with_group(int group) const { return group_contacts_[group]; }
  bool touching(int group, int index) const;
  // Teleports the car (tests and scripted scenes).
  void set_car_pose(const Pose2& pose, double forward_speed = 0.0, double yaw_rate = 0.0);

  // Closest ray hit from `origin` at world angle `angle` within max_dist, among objects of
  // `group`, occluded by solid bodies of any group (the car itself is ignored). Returns max_dist
  // when nothing of `group` is visible.
  double ray_distance(const Vec2& origin, double angle, double max_dist, int group) const;

 private:
  struct Obj {
    int group = 0, index = 0;
    ObjectKind kind = ObjectKind::Hazard;
    b2Body* body = nullptr;   // null for bodiless areas
    Pose2 home;               // layout pose (centre of motion)
    Motion motion;            // hazards/pillars; gremlins get the reference circle
  };
  void update_kinematic(double t_next, double dt);
  void count_contacts();
  const Obj* find(int group, int index) const;

  const Scenario& scenario_;
  CarParams params_;
  std::unique_ptr<b2World> world_;
  b2Body* car_ = nullptr;
  std::vector<Obj> objs_;
  std::vector<int> group_first_;      // index into objs_ of each group's first object
  std::vector<int> group_contacts_;
  std::vector<char> obj_touching_;
  double time_ = 0.0;
};

}  // namespace usc
