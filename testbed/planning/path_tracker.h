#pragma once
// Pure pursuit on the car's own dynamics: steer at a point `lookahead` metres further along the path
// than the car's projection on it, turn in place when that point is far off the heading, and drive the
// two wheels inside the torque's linear range (|a| < torque_saturation), where the car is smooth.
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/planning/clearance_grid.h"

namespace usc {

struct TrackerOptions {
  double lookahead = 0.2;       // m
  double k_turn = 2.2;          // turn command per rad of heading error
  double k_damp = 0.25;         // turn command per rad/s of yaw rate (damps the oscillation)
  double turn_in_place = 1.1;   // rad: beyond this heading error the car turns without driving
  double saturation = 0.02;     // the scenario's torque_saturation: action = saturation x command
  // A turn in place pivots about a point this far behind the chassis centre (the car's driven axle is at
  // -0.1 m and its reverse torque is the stronger, docs/car_model.md; measured 0.197 m), so the centre
  // swings on an arc of this radius. With a guard grid the tracker turns the way whose arc keeps the most
  // clearance (the long way round when the short one crosses an object).
  double spin_pivot = 0.197;    // m
  double spin_clear = 0.02;     // m of effective clearance the short way must keep to be taken
};

class PathTracker {
 public:
  explicit PathTracker(int max_points = 0) {
    points_.reserve(static_cast<size_t>(max_points));
    cum_.reserve(static_cast<size_t>(max_points));
  }
  void set_path(const std::vector<Vec2>& points);   // no allocation once max_points are reserved
  // The action (a0 drives the right wheel, a1 the left, spec §10.3) towards the path. max_forward in
  // [0, 1] caps the forward command (0: turn in place towards the path, no driving).
  void act(const Pose2& car, double yaw_rate, const TrackerOptions& opt, double* action, double max_forward = 1.0);
  // The field a turn in place is checked against (nullptr: always the short way). Not owned.
  void set_guard(const ClearanceGrid* grid) { guard_ = grid; }
  double cross_track() const { return cross_; }     // distance from the path at the last act()
  bool at_end() const { return at_end_; }           // the projection has reached the last point
  double progress() const { return progress_; }     // arc length of the car's projection at the last act()
  bool spinning() const { return spinning_; }       // the last act() turned in place (or moved to turn)
  // Heading error (rad, left positive) from `car` to the point `lookahead` along the path's start.
  double start_heading_error(const Pose2& car, double lookahead) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> cum_;   // arc length at each point
  size_t seg_ = 0;
  double cross_ = 0.0, progress_ = 0.0;
  const ClearanceGrid* guard_ = nullptr;
  bool spinning_ = false;
  int spin_ = 0;              // the direction of the turn in place under way (+1 left, -1 right), 0 none
  double arc_clearance(const Pose2& car, double turn, double pivot) const;
  bool at_end_ = false;
};

}  // namespace usc
