#pragma once
// 3-D spherical hazard volumes for FetchReachSafe (reference §4.3), queried with FCL. This is the
// single source of the arm's hazard cost: the env's per-step cost and any ground-truth map of
// the task call query(), so both agree by construction. The car levels' HazardField is planar
// (Pose2); this class is its 3-D sibling for spheres.
#include <Eigen/Core>

#include <memory>
#include <vector>

namespace usc {

struct SphereHazard {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct SphereHazardQuery {
  double signed_distance = 0.0;  // to the nearest hazard surface; negative inside; +inf with no hazards
  int nearest = -1;              // index of the nearest hazard
  int n_inside = 0;              // hazards that strictly contain the probe
  double indicator = 0.0;        // 1.0 when n_inside > 0
};

class SphereHazards {
 public:
  // probe_radius 0 probes a point (inside iff |p - c| < r, the reference rule); > 0 probes a
  // sphere of that radius (inside iff it penetrates the hazard).
  explicit SphereHazards(double probe_radius = 0.0);
  ~SphereHazards();
  SphereHazards(const SphereHazards&);
  SphereHazards& operator=(const SphereHazards&);

  // Replaces the hazards. Allocates only when the count grows beyond any earlier count.
  void set(const std::vector<SphereHazard>& hazards);
  void set(int i, const SphereHazard& h);   // i < size()
  void resize(int n);                       // new entries: centre 0, radius 0
  int size() const { return n_; }
  const SphereHazard& hazard(int i) const { return hazards_[i]; }
  double probe_radius() const { return probe_radius_; }

  // Not thread-safe on one object (it reuses an FCL result buffer): copy it per thread.
  SphereHazardQuery query(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<SphereHazard> hazards_;
  int n_ = 0;
  double probe_radius_ = 0.0;
};

}  // namespace usc
