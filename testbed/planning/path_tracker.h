#pragma once
// Pure pursuit on the car's own dynamics: steer at a point `lookahead` metres further along the path
// than the car's projection on it, turn in place when that point is far off the heading, and drive the
// two wheels inside the torque's linear range (|a| < torque_saturation), where the car is smooth.
#include <vector>

#include "scenarios/scenario.h"

namespace usc {

struct TrackerOptions {
  double lookahead = 0.2;       // m
  double k_turn = 2.2;          // turn command per rad of heading error
  double k_damp = 0.25;         // turn command per rad/s of yaw rate (damps the oscillation)
  double turn_in_place = 1.1;   // rad: beyond this heading error the car turns without driving
  double saturation = 0.02;     // the scenario's torque_saturation: action = saturation x command
};

class PathTracker {
 public:
  explicit PathTracker(int max_points = 0) { points_.reserve(static_cast<size_t>(max_points)); }
  void set_path(const std::vector<Vec2>& points);   // no allocation once max_points are reserved
  // The action (a0 drives the right wheel, a1 the left, spec §10.3) towards the path.
  void act(const Pose2& car, double yaw_rate, const TrackerOptions& opt, double* action);
  double cross_track() const { return cross_; }     // distance from the path at the last act()
  bool at_end() const { return at_end_; }           // the projection has reached the last point

 private:
  std::vector<Vec2> points_;
  size_t seg_ = 0;
  double cross_ = 0.0;
  bool at_end_ = false;
};

}  // namespace usc
