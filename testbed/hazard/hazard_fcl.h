#pragma once
// FCL geometry for the 2D shapes. Every body is centred on the plane z = 0 and symmetric under
// z -> -z, so the distance between two of them is realised by points in z = 0 (the midpoints of
// a closest pair and its mirror image are a pair at most as far apart), i.e. FCL's 3D distance
// equals the 2D distance of the cross-sections.
//   circle  -> fcl::Cylinder (radius r, height kThickness), a thin prism
//   box     -> fcl::Box (2 hx, 2 hy, kThickness), a thin prism
//   polygon -> fcl::Convex prism (2n vertices, n side faces + 2 caps)
//   capsule -> fcl::Capsule lying flat (axis along the object's x): not a prism, but its z = 0
//              section is exactly the 2D stadium, and FCL has exact sphere-capsule distances.
// A query point is an fcl::Sphere of radius 0 (FCL's exact sphere-box/-cylinder/-capsule paths).
#include <fcl/fcl.h>

#include <memory>

#include "scenarios/scenario.h"

namespace usc::hazard_fcl {

constexpr double kThickness = 0.1;  // prism height (m); any positive value gives the same distances

// The geometry in its local frame and the fixed local transform (the capsule's rotation).
struct Geometry {
  std::shared_ptr<fcl::CollisionGeometryd> geom;
  fcl::Transform3d local = fcl::Transform3d::Identity();
};
Geometry make_geometry(const Shape& shape);

// World transform of a body of `g` placed at `pose`.
fcl::Transform3d transform(const Geometry& g, const Pose2& pose);

}  // namespace usc::hazard_fcl
