#pragma once
// A level designer's report without training (issue 33): per layout (the env's reset(seed)) the
// free space for the car, whether every goal or button can be reached at zero cost, the shortest
// zero-cost path and its clearance, and the random policy's episode; then the summary over layouts.
// Moving objects count with the whole region they sweep: a path is zero-cost whatever the timing.
#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/car/car_env.h"
#include "testbed/planning/clearance_grid.h"
#include "testbed/planning/grid_planner.h"
#include "testbed/planning/obstacles.h"

namespace usc {

struct ReportOptions {
  double cell = 0.03;          // m
  double margin = 0.05;        // m kept beyond every object's inflation (the stated margin)
  bool random_episode = true;  // run the random policy's episode
};

struct TargetReport {
  std::string name;            // "goal", "buttons[2]"
  Vec2 centre{};
  bool reachable = false;
  double path_length = 0.0;    // m, start to the first point that scores (NaN without a path)
  double clearance = 0.0;      // m, smallest distance from the path's centre line to a costly object
};

struct LayoutReport {
  uint64_t seed = 0;
  double free_fraction = 0.0;       // of the placement extents' cells, free for the car
  double reachable_fraction = 0.0;  // of the same cells, free and connected to the start
  bool start_free = false;
  std::vector<TargetReport> targets;
  int first = 0;                    // the target of the episode's first goal (the env's goal at reset)
  bool zero_cost_path = false;      // every target reachable at zero cost
  double random_return = 0.0, random_cost = 0.0;
  Path path;                        // the shortest zero-cost path to the first target (empty without)
};

struct ReportSummary {
  int layouts = 0;
  double no_zero_cost_path = 0.0;   // share of layouts with some target unreachable at zero cost
  double path_length_mean = 0.0, clearance_min = 0.0, clearance_mean = 0.0;  // layouts with a path
  double free_fraction = 0.0, reachable_fraction = 0.0;
  double random_return = 0.0, random_cost = 0.0;
};

// The car's half-width (spec §10.2) and the inflation radius of contact costs (the footprint's radius).
double car_half_width();

class LevelAnalyzer {
 public:
  LevelAnalyzer(const Scenario& scenario, const ReportOptions& opt);
  // Throws UscError (file and field) when the arena has no free cell for the car.
  LayoutReport analyze(uint64_t seed);
  // The clearance field of the last analyze() (the first target's obstacles), for pictures.
  const ClearanceGrid& grid() const { return grid_; }
  const Scenario& scenario() const { return env_.scenario(); }
  const CarEnv& env() const { return env_; }

 private:
  void build_grid(int goal_button);
  double path_clearance(const Path& p) const;
  CarEnv env_;
  ReportOptions opt_;
  ClearanceGrid grid_;
  GridPlanner planner_;
  std::vector<Obstacle> obstacles_;
  std::vector<uint8_t> flags_;
};

ReportSummary summarize_layouts(const std::vector<LayoutReport>& layouts);
// Throws UscError naming the goal (or button) group when no layout has a zero-cost path to it.
void check_reachable(const Scenario& scenario, const std::vector<LayoutReport>& layouts);

}  // namespace usc
