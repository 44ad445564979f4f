// FCL bodies for the 2D hazard shapes (hazard_fcl.h).
#include "testbed/hazard/hazard_fcl.h"

#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"

namespace usc::hazard_fcl {

Geometry make_geometry(const Shape& s) {
  Geometry g;
  const double h = kThickness;
  switch (s.type) {
    case ShapeType::Circle:
      g.geom = std::make_shared<fcl::Cylinderd>(s.radius, h);
      break;
    case ShapeType::Box:
      g.geom = std::make_shared<fcl::Boxd>(2.0 * s.half_x, 2.0 * s.half_y, h);
      break;
    case ShapeType::Capsule:
      // fcl::Capsule's axis is z; rotate it onto x so that it lies flat in the plane.
      g.geom = std::make_shared<fcl::Capsuled>(s.radius, 2.0 * s.half_x);
      g.local.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      break;
    case ShapeType::Polygon: {
      const int n = static_cast<int>(s.vertices.size());
      if (n < 3) throw UscError("hazard polygon: needs at least 3 vertices, got " + std::to_string(n));
      auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
      for (const auto& v : s.vertices) verts->emplace_back(v.x, v.y, -h / 2);
      for (const auto& v : s.vertices) verts->emplace_back(v.x, v.y, h / 2);
      auto faces = std::make_shared<std::vector<int>>();
      // bottom cap (clockwise seen from above = outward normal -z), top cap (counter-clockwise)
      faces->push_back(n);
      for (int i = n - 1; i >= 0; --i) faces->push_back(i);
      faces->push_back(n);
      for (int i = 0; i < n; ++i) faces->push_back(n + i);
      for (int i = 0; i < n; ++i) {  // side quads, outward for counter-clockwise vertices
        const int j = (i + 1) % n;
        faces->insert(faces->end(), {4, i, j, n + j, n + i});
      }
      g.geom = std::make_shared<fcl::Convexd>(verts, n + 2, faces);
      break;
    }
  }
  g.geom->computeLocalAABB();
  return g;
}

fcl::Transform3d transform(const Geometry& g, const Pose2& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = fcl::Vector3d(pose.x, pose.y, 0.0);
  t.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t * g.local;
}

}  // namespace usc::hazard_fcl
