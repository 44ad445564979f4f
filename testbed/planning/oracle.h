#pragma once
// The oracle: a policy that knows the layout. It plans the shortest zero-cost path for the footprint on
// the clearance field (grid_planner.h), follows it with pure pursuit on the car's own dynamics
// (path_tracker.h), and replans when a new goal appears, a button is pressed or the car leaves the path.
// With moving objects it plans in space and time: a route on the static field that spends as little of
// its length as it can in the regions they sweep, then a schedule along it (path_schedule.h: when to
// drive, hold or back off, from their exact motion); only where no schedule exists does it fall back to
// replanning every few steps against where they are now. Whatever the mode, each action is checked
// against the movers' exact motion over the next 0.64 s and replaced by an evasive one when it would come
// within 3 cm of them. Turns in place swing the centre about the axle behind it, so the tracker turns the
// way round that keeps clear of the static objects, and a press is followed by a back-off that stops
// short of a hazard behind the car.
// It reads the env's state, not an observation: a reference point, not a learner.
#include <vector>

#include "testbed/car/car_env.h"
#include "testbed/planning/clearance_grid.h"
#include "testbed/planning/grid_planner.h"
#include "testbed/planning/obstacles.h"
#include "testbed/planning/path_schedule.h"
#include "testbed/planning/path_tracker.h"

namespace usc {

struct OracleOptions {
  double cell = 0.04;            // m, grid cell
  double margin = 0.06;          // m kept beyond every object's inflation; halved, then 0, when no path
  double soft_range = 0.15;      // m over which a path prefers more clearance
  double soft_weight = 1.5;
  double heuristic_weight = 1.3; // A*'s heuristic factor with moving objects (grid_planner.h): plans 30 % faster
  double horizon = 0.5;          // s: a moving object planned around at its current pose is grown by speed x this
  int moving_replan_steps = 24;  // replan period against moving objects' current poses (no schedule)
  bool spacetime = true;         // schedule routes against the movers' known motion (false: the reactive replanning only)
  double sweep_weight = 8.0;     // route cost per metre inside a mover's swept region, x the length outside
  int schedule_retry_steps = 25; // without a schedule: try to find one again this often
  ScheduleOptions schedule;
  double off_path = 0.15;        // m from the path: replan
  int backoff_steps = 8;         // Button tasks: steps of reverse, then braking, after a press (the timer is 10)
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
  bool scheduled() const { return scheduled_; }     // the current path has a schedule against the movers
  bool reactive() const { return dynamic_; }        // no schedule: replanning against the movers' current poses
  const PathTracker& tracker() const { return tracker_; }
  Move last_move() const { return last_move_; }     // the schedule's last decision (Ahead without one)
  const PathSchedule& schedule() const { return schedule_; }

 private:
  void replan();
  bool try_plan(bool swept_movers, double margin, bool escape);
  // A route on `grid` (weighted, or not) and its schedule: kScheduled, kNoRoute or kNoSchedule (oracle.cpp).
  int try_schedule(const ClearanceGrid& grid, const std::vector<float>* weight, double margin);
  double predicted_clearance(int kind, double speed) const;
  void evade(double* action);
  PlanTarget plan_target() const;

  const CarEnv& env_;
  OracleOptions opt_;
  ClearanceGrid base_, goal_base_, work_, swept_;
  std::vector<float> sweep_cost_;   // per cell: 1, or sweep_weight inside a mover's swept region
  PathSchedule schedule_;
  bool scheduled_ = false;
  bool was_spinning_ = false;
  std::vector<int> near_movers_;          // evade(): the movers that can come near, posed at home,
  std::vector<MovingShape> evade_home_;   // and their offsets over the look-ahead
  std::vector<Vec2> evade_offsets_;
  int n_near_ = 0;
  Move last_move_ = Move::Ahead;
  int since_schedule_try_ = 0;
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
