#pragma once
// Exact 2D geometry of the hazard shapes, used for the inside depth (penetration depth) of the
// hazard field and as the analytic reference the FCL distances are tested against.
//
// Every Shape is written as a convex core swept by a disc: circle = point + r, capsule =
// segment + r, box / polygon = polygon + 0. For convex cores A, B the signed distance of the swept
// shapes is sd_core(A, B) - rA - rB, where sd_core is the Euclidean distance when A, B are apart
// and minus the penetration depth (length of the minimum translation, found exactly by the
// separating-axis theorem over the edge normals of both cores) when they overlap.
#include <array>

#include "scenarios/scenario.h"

namespace usc::geo {

// A convex core in world coordinates: 1 vertex (point), 2 (segment) or 3..8 (CCW polygon).
struct Core {
  std::array<Vec2, 8> v{};
  int n = 1;
  double radius = 0.0;  // the disc swept along the core
};

// The shape placed at `pose` (rotation by yaw, then translation).
Core posed(const Shape& shape, const Pose2& pose);

// Signed distance between two posed shapes (negative = penetration depth).
double signed_distance(const Core& a, const Core& b);
// Signed distance from a point to a posed shape: distance outside, minus the distance to the
// boundary inside. For a circle this is exactly sqrt(dx^2 + dy^2) - r.
double signed_distance(const Core& a, double x, double y);

// Distance from p to the segment [a, b].
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);

}  // namespace usc::geo
