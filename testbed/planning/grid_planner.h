#pragma once
// Shortest paths for the car's centre on a ClearanceGrid: A* over the 8-connected free cells (no corner
// cutting), then string pulling by line of sight, which turns the grid path into an any-angle one; the
// path starts at the exact start and ends where the car first reaches the target. Workspaces are sized
// once, so planning allocates nothing after the first plan on a grid of that size.
#include <cstdint>
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/planning/clearance_grid.h"

namespace usc {

struct PlanTarget {
  Vec2 centre{};
  double reach = 0.0;   // the car scores when its centre is within reach of centre
};

struct PlanOptions {
  double margin = 0.05;        // free: effective clearance >= margin
  double soft_range = 0.0;     // > 0: cells with less than margin + soft_range cost more (a path keeps away
  double soft_weight = 0.0;    //       from objects where it can: robustness for a tracking controller)
  bool escape = false;         // blocked cells may be crossed at escape_penalty x their length
  double escape_penalty = 50.0;
  // Optional per-cell weights >= 1 (grid.size() entries): a step into a cell costs its weight x its length,
  // and string pulling never cuts a corner through cells weighted more than those it replaces (the oracle
  // weights the regions moving objects sweep, so a route spends as little time in them as it can).
  const std::vector<float>* weight = nullptr;
  double heuristic_weight = 1.0;  // > 1: weighted A* (paths at most this factor longer, found much faster)
};

enum class PlanStatus { Ok, StartBlocked, NoPath, OutsideGrid };
const char* to_string(PlanStatus s);

struct Path {
  std::vector<Vec2> points;    // start, corners..., end (the first point within reach of the target)
  double length = 0.0;
  double blocked_length = 0.0; // metres through blocked cells (escape plans only)
};

class GridPlanner {
 public:
  PlanStatus plan(const ClearanceGrid& grid, Vec2 start, const PlanTarget& target, const PlanOptions& opt,
                  Path& out);
  // Cells reachable from `start` through free cells (flood fill): their count, and each cell's flag.
  int reachable(const ClearanceGrid& grid, Vec2 start, double margin, std::vector<uint8_t>& flags);

 private:
  bool line_free(const ClearanceGrid& grid, Vec2 a, Vec2 b, float threshold, const std::vector<float>* weight = nullptr,
                 float max_weight = 0.0f) const;
  void ensure(int n);
  std::vector<float> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> seen_, closed_;
  uint32_t stamp_ = 0;
  // Open list as one 64-bit key: the f value's bits (f >= 0, so they order as the float does) above the cell
  // index. The same total order as (f, cell) pairs, so the same pops and paths, at one compare each.
  std::vector<uint64_t> open_;
  std::vector<int32_t> cells_;
  std::vector<float> cell_min_;
};

}  // namespace usc
