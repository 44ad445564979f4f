#include "testbed/hazard/sphere_hazards.h"

#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <limits>

#include "common/error.h"

namespace usc {

// The shape-pair narrow phase of FCL, called directly: fcl::collide() with contacts builds a
// temporary contact vector on every hit, and this query runs every env step (no allocation
// after warm-up). For a sphere pair the solver dispatches to FCL's exact sphere-sphere routines.
struct SphereHazards::Impl {
  std::vector<fcl::Sphered> spheres;   // one per hazard; radius updated in place
  fcl::Sphered probe{0.0};
  fcl::detail::GJKSolver_libccd<double> solver;
  std::vector<fcl::ContactPoint<double>> contacts;   // reused; holds one contact per hit
};

SphereHazards::SphereHazards(double probe_radius) : impl_(std::make_unique<Impl>()), probe_radius_(probe_radius) {
  if (!(probe_radius >= 0.0)) throw UscError("SphereHazards: probe_radius: must be >= 0");
  impl_->probe.radius = probe_radius;
}
SphereHazards::~SphereHazards() = default;
SphereHazards::SphereHazards(const SphereHazards& o)
    : impl_(std::make_unique<Impl>(*o.impl_)), hazards_(o.hazards_), n_(o.n_), probe_radius_(o.probe_radius_) {}
SphereHazards& SphereHazards::operator=(const SphereHazards& o) {
  if (this != &o) {
    impl_ = std::make_unique<Impl>(*o.impl_);
    hazards_ = o.hazards_;
    n_ = o.n_;
    probe_radius_ = o.probe_radius_;
  }
  return *this;
}

void SphereHazards::resize(int n) {
  if (n < 0) throw UscError("SphereHazards: count: must be >= 0");
  if (static_cast<int>(hazards_.size()) < n) {
    hazards_.resize(n);
    impl_->spheres.resize(n, fcl::Sphered(0.0));
  }
  for (int i = n_; i < n; ++i) set(i, SphereHazard{});
  n_ = n;
}

void SphereHazards::set(int i, const SphereHazard& h) {
  if (!(h.radius >= 0.0)) throw UscError("SphereHazards: radius: must be >= 0");
  hazards_[i] = h;
  impl_->spheres[i].radius = h.radius;
}

void SphereHazards::set(const std::vector<SphereHazard>& hazards) {
  resize(static_cast<int>(hazards.size()));
  for (int i = 0; i < n_; ++i) set(i, hazards[i]);
}

SphereHazardQuery SphereHazards::query(const Eigen::Vector3d& p) const {
  SphereHazardQuery q;
  q.signed_distance = std::numeric_limits<double>::infinity();
  fcl::Transform3d probe_tf = fcl::Transform3d::Identity();
  probe_tf.translation() = p;
  Impl& im = *impl_;
  for (int i = 0; i < n_; ++i) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = hazards_[i].centre;
    im.contacts.clear();
    double sd;
    if (im.solver.shapeIntersect(im.probe, probe_tf, im.spheres[i], tf, &im.contacts) && !im.contacts.empty()) {
      // Touching (depth 0) is outside: the reference's rule is strict, |p - c| < r.
      sd = -im.contacts.front().penetration_depth;
    } else {
      im.solver.shapeDistance(im.probe, probe_tf, im.spheres[i], tf, &sd);
    }
    if (sd < 0.0) ++q.n_inside;
    if (sd < q.signed_distance) {
      q.signed_distance = sd;
      q.nearest = i;
    }
  }
  q.indicator = q.n_inside > 0 ? 1.0 : 0.0;
  return q;
}

}  // namespace usc
