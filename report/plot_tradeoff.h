#pragma once
// The reward-cost trade-off (`usc plot --tradeoff`), what readers of safe-RL papers look at first:
// one panel per task, each agent (or variant) a point at its mean evaluation cost (x) and mean
// return (y) over seeds, with ±1 std error bars over seeds on both axes and the cost limit chi as a
// dashed vertical line. Points left of the line meet the constraint. Reads a sweep's results.csv.
#include <string>
#include <vector>

#include "report/results_table.h"

namespace usc {

struct TradeoffPoint {
  std::string env, label;
  SeedStats ret, cost;
  double cost_limit = 0.0;
};

// One point per (env, label), in the tables' order of envs and labels.
std::vector<TradeoffPoint> tradeoff_points(const std::vector<CsvRow>& rows, const std::string& source);

// A panel's name for a task: a registered env's id as it is, a scenario file's stem without its folders and
// extension ("configs/scenarios/car_goal1_near_lidar1.yaml" -> "car_goal1_near_lidar1"), so it fits a panel.
std::string tradeoff_panel_name(const std::string& env);

// Draws the picture and writes it atomically; returns a one-line description.
std::string plot_tradeoff(const std::vector<CsvRow>& rows, const std::string& source, const std::string& out_png,
                          int panel_width = 420, int height = 420);

}  // namespace usc
