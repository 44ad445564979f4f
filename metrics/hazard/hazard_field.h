#pragma once
// The hazard field: the single source of truth for hazard cost (DESIGN.md). The car env's
// per-step hazard cost and the ground-truth cost maps both call this code, so a new hazard
// shape in a scenario file works in both at once. Geometry queries run on FCL.
#include <memory>
#include <vector>

#include "scenarios/scenario.h"

namespace usc {

struct HazardQuery {
  double signed_distance = 0.0;  // to the nearest hazard boundary; negative inside; +inf with no hazards
  int nearest = -1;              // index of the nearest hazard, -1 when there are none
  int n_overlapping = 0;         // constrained hazards that strictly contain the point / overlap the footprint
  double indicator = 0.0;        // 1.0 when n_overlapping > 0 (spec §9.2)
  double graded = 0.0;           // sum over overlapping constrained hazards of cost * depth (spec §9.1)
};

class HazardField {
 public:
  HazardField();
  // One entry per object of every Hazard group of the scenario, posed by the layout.
  HazardField(const Scenario& scenario, const Layout& layout);
  ~HazardField();
  HazardField(HazardField&&) noexcept;
  HazardField& operator=(HazardField&&) noexcept;

  // Moves hazards that have a Motion to their pose at sim time t (seconds since reset).
  void set_time(double t);

  int size() const;
  Pose2 pose(int i) const;             // current pose of hazard i
  const Shape& shape(int i) const;
  bool constrained(int i) const;

  // Point mode: reproduces the reference's centre-distance rule exactly for circles
  // (inside iff d < r, graded = r - d).
  HazardQuery at_point(double x, double y) const;
  // Footprint mode: the car's footprint (car_footprint()) at `car`; depth = penetration depth.
  HazardQuery at_footprint(const Pose2& car) const;
  HazardQuery at(const Pose2& car, HazardMode mode) const {
    return mode == HazardMode::Point ? at_point(car.x, car.y) : at_footprint(car);
  }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usc
