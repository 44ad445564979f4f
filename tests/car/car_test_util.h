#pragma once
// Helpers for car tests: an empty scenario and hand-made layouts.
#include "scenarios/scenario.h"
#include "testbed/car/car_world.h"

namespace usc::test {

inline Scenario empty_scenario() {
  Scenario s;
  s.name = "empty";
  s.file = "<test>";
  s.placement = {-5, -5, 5, 5};
  return s;
}

// Runs `steps` env steps of 0.04 s at constant action (a0, a1) and returns the world.
struct Drive {
  double forward = 0.0, yaw_rate = 0.0;  // means over the measured window
};

inline double forward_speed(const CarWorld& w) {
  const Pose2 p = w.car_pose();
  const Vec2 v = w.car_velocity();
  return v.x * std::cos(p.yaw) + v.y * std::sin(p.yaw);
}

}  // namespace usc::test
