#pragma once
// The hazard field: the single source of truth for hazard cost (DESIGN.md). The car env's
// per-step hazard cost and the ground-truth cost maps both call this code, so a new hazard
// shape in a scenario file works in both at once. Geometry queries run on FCL.
//
// How a query is answered (docs/cost_maps.md): each hazard is an FCL object (a thin prism, see
// hazard_fcl.h). Candidates are culled by bounding circles (or FCL's DynamicAABBTree broad phase
// for many hazards); containment and the inside depth come from the exact 2D geometry
// (shape2d.h); the outside distance to the nearest hazard is an FCL distance query.
// Queries reuse internal FCL query objects: one HazardField must not be queried from two
// threads at once (make one field per thread).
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
  double cost(int i) const;            // the group's cost scale (ObjectGroup::cost)
  int group(int i) const;              // index into Scenario::groups
  double bounding_radius(int i) const; // of the shape about its pose
  double time() const;                 // the last set_time() (0 after construction)
  bool moving() const;                 // any hazard has a Motion

  // Which way candidates are found: a bounding-circle loop, FCL's DynamicAABBTree broad phase,
  // or Auto (the tree from kTreeMinHazards hazards on, where it pays; see docs/benchmarks.md).
  enum class BroadPhase { Auto, Linear, Tree };
  static constexpr int kTreeMinHazards = 256;
  void set_broad_phase(BroadPhase b);

  // Point mode: reproduces the reference's centre-distance rule exactly for circles
  // (inside iff d < r, graded = r - d).
  HazardQuery at_point(double x, double y) const;
  // Footprint mode: the car's footprint (car_footprint()) at `car`; depth = penetration depth.
  HazardQuery at_footprint(const Pose2& car) const;
  HazardQuery at(const Pose2& car, HazardMode mode) const {
    return mode == HazardMode::Point ? at_point(car.x, car.y) : at_footprint(car);
  }
  // The indices of the constrained hazards counted in n_overlapping, ascending.
  void overlapping(const Pose2& car, HazardMode mode, std::vector<int>& out) const;
  // Signed distance from a point to hazard i alone, through FCL outside and the exact 2D depth inside.
  double signed_distance_to(int i, double x, double y) const;
  // The exact 2D signed distance of the probe (point or posed footprint) to hazard i: the value
  // whose sign decides overlap and whose negation is the depth. The cost maps rasterise with it.
  double signed_distance_2d(int i, const Pose2& probe, HazardMode mode) const;
  // Bounding radius of the car footprint about the car's pose.
  static double footprint_radius();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usc
