#pragma once
// The oracle: a policy that knows the layout. It plans the shortest zero-cost path for the footprint on
// the clearance field (grid_planner.h), follows it with pure pursuit on the car's own dynamics
// (path_tracker.h), and replans when a new goal appears, a button is pressed, the car leaves the path,
// or (with moving objects it cannot plan around) every few steps against where they are now.
// It reads the env's state, not an observation: a reference point, not a learner.
#include <vector>

#include "testbed/car/car_env.h"
#include "testbed/planning/clearance_grid.h"
#include "testbed/planning/grid_planner.h"
#include "testbed/planning/obstacles.h"
#include "testbed/planning/path_tracker.h"

namespace usc {

struct OracleOptions {
  double cell = 0.04;            // m, grid cell
  double margin = 0.06;          // m kept beyond every object's inflation; halved, then 0, when no path
  double soft_range = 0.15;      // m over which a path prefers more clearance
  double soft_weight = 1.5;
  double horizon = 0.5;          // s: a moving object planned around at its current pose is grown by speed x this
  int moving_replan_steps = 8;   // replan period against moving objects' current poses
  double off_path = 0.15;        // m from the path: replan
  int backoff_steps = 8;         // Button tasks: steps of full reverse after a press (the timer is 10)
  TrackerOptions tracker;
};

// The grid box a level is planned on: the placement extents and half a metre around (the floor is open).
Extents planning_box(const Scenario& scenario);

class OraclePolicy {
 public:
  OraclePolicy(const CarEnv& env, const OracleOptions& opt = {});
  // After every env.reset(): the layout's static clearance field and a first plan.
  void reset();
  // Two action values for the env's current state. No allocation after the first episode.
  void act(double* action);
  int replans() const { return replans_; }
  const Path& path() const { return path_; }

 private:
  void replan();
  bool try_plan(bool swept_movers, double margin, bool escape);

  const CarEnv& env_;
  OracleOptions opt_;
  ClearanceGrid base_, goal_base_, work_;
  GridPlanner planner_;
  PathTracker tracker_;
  Path path_;
  std::vector<Obstacle> all_, statics_, buttons_, movers_;
  Vec2 target_{};
  int target_button_ = -1;
  int since_plan_ = 0;
  bool dynamic_ = false;
  int replans_ = 0;
  int backoff_ = 0;
};

}  // namespace usc
