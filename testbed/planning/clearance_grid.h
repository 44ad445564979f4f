#pragma once
// The clearance field on a fine square grid: per cell the exact distance from the cell's centre to the
// nearest costly object (raw), and the margin the car's centre has there once every object's inflation
// (the footprint radius for contact costs) is taken off (effective). A cell is free when effective >=
// the planner's margin. Distances beyond `cap` are stored as cap: only the near field matters.
#include <cstdint>
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/planning/obstacles.h"

namespace usc {

class ClearanceGrid {
 public:
  // Sizes the grid over `box` with square cells of about `cell` metres (allocates; once per level).
  void resize(const Extents& box, double cell);
  // Every cell back to `cap` (nothing near), then each obstacle rasterised over its neighbourhood.
  void clear(double cap);
  // Adds obstacles: `swept` uses a moving object's swept region, else its current shape; `grow` is added
  // to every inflation (a moving object's travel over a planning horizon).
  void add(const Obstacle& o, bool swept, double grow = 0.0);
  void add(const std::vector<Obstacle>& obs, bool swept) { for (const Obstacle& o : obs) add(o, swept); }
  void copy_from(const ClearanceGrid& o);  // same size: no allocation

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  double cell() const { return h_; }
  const Extents& box() const { return box_; }
  double cap() const { return cap_; }
  double x(int c) const { return box_.xmin + (c + 0.5) * h_; }
  double y(int r) const { return box_.ymin + (r + 0.5) * h_; }
  // The cell holding (x, y), or -1 outside the grid.
  int index(double x, double y) const;
  float raw(int k) const { return raw_[static_cast<size_t>(k)]; }
  float effective(int k) const { return eff_[static_cast<size_t>(k)]; }
  const std::vector<float>& raw_values() const { return raw_; }

 private:
  Extents box_;
  int rows_ = 0, cols_ = 0;
  double h_ = 0.04, cap_ = 1.0;
  std::vector<float> raw_, eff_;
};

}  // namespace usc
