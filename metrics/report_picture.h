#pragma once
// The picture of one layout in `usc scenario report`: the level drawn over its clearance field (distance
// to the nearest costly object), the cells the car's centre may not enter shaded, and the shortest
// zero-cost path in red.
#include <string>

#include "testbed/car/car_env.h"
#include "testbed/planning/clearance_grid.h"
#include "testbed/planning/grid_planner.h"

namespace usc {

// PNG bytes, `size` x `size` pixels; `margin` is the planner's (cells with less effective clearance are shaded).
std::string report_png(const CarEnv& env, const ClearanceGrid& grid, const Path& path, double margin, int size,
                       const std::string& title);

}  // namespace usc
