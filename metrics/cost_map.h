#pragma once
// Ground-truth cost maps: H x W grids over a scenario's arena of the hazard field's indicator
// cost, graded cost and signed distance (docs/cost_maps.md). Every cell value equals the hazard
// field's query at the cell centre, bit for bit (tests/metrics); the maps are just faster.
#include <cstdint>
#include <string>
#include <vector>

#include "testbed/hazard/hazard_field.h"
#include "scenarios/scenario.h"

namespace usc {

// A row-major grid of values over a rectangle. Row 0 is the bottom row (y = ymin side), column 0
// the left (x = xmin); cell (r, c) is the square centred at (x(c), y(r)).
struct Grid {
  int rows = 0, cols = 0;
  Extents box;
  std::vector<double> v;

  Grid() = default;
  Grid(int rows_, int cols_, const Extents& box_, double fill = 0.0)
      : rows(rows_), cols(cols_), box(box_), v(static_cast<size_t>(rows_) * cols_, fill) {}
  double& at(int r, int c) { return v[static_cast<size_t>(r) * cols + c]; }
  double at(int r, int c) const { return v[static_cast<size_t>(r) * cols + c]; }
  double dx() const { return (box.xmax - box.xmin) / cols; }
  double dy() const { return (box.ymax - box.ymin) / rows; }
  double x(int c) const { return box.xmin + (c + 0.5) * dx(); }
  double y(int r) const { return box.ymin + (r + 0.5) * dy(); }
  double min() const;
  double max() const;
  bool same_shape(const Grid& o) const { return rows == o.rows && cols == o.cols; }
};

// The arena a map covers: the placement extents grown by `margin` on every side (the car may
// leave the placement square, and hazards placed with keepout 0.18 < radius 0.2 poke out of it).
inline constexpr double kArenaMargin = 0.25;
Extents arena_extents(const Scenario& scenario, double margin = kArenaMargin);

// How headings are handled. Point mode is heading-independent (one pass). Footprint mode and
// predicted maps either use one fixed heading or reduce over `headings` evenly spaced headings
// k 2pi / headings: Max is the worst heading (max cost, min signed distance), Mean the average.
enum class HeadingReduce { Fixed, Max, Mean };
const char* to_string(HeadingReduce r);

struct MapSpec {
  int rows = 128, cols = 128;
  Extents box;                        // usually arena_extents(scenario)
  HazardMode mode = HazardMode::Point;
  HeadingReduce reduce = HeadingReduce::Fixed;
  double heading = 0.0;               // rad, for Fixed
  int headings = 16;                  // for Max / Mean
  std::vector<double> heading_list() const;
};

// A square N x N map spec over the scenario's arena in the scenario's own hazard mode.
MapSpec default_map_spec(const Scenario& scenario, int n = 128);

enum MapKind : unsigned { kIndicatorMap = 1u, kGradedMap = 2u, kDistanceMap = 4u, kAllMaps = 7u };

struct CostMaps {
  Grid indicator;        // 1 where some constrained hazard strictly contains the point / overlaps the car
  Grid graded;           // sum of cost * depth (spec §9.1)
  Grid signed_distance;  // to the nearest hazard (m), negative inside; +inf without hazards
};

// Maps of `field` at its current time (set_time) for the kinds asked for (others stay empty).
// Indicator and graded cells are rasterised hazard by hazard over each hazard's bounding box
// with the field's exact 2D test; the distance map asks the field at every cell (FCL).
CostMaps ground_truth_maps(const HazardField& field, const MapSpec& spec, unsigned kinds = kAllMaps);

}  // namespace usc
