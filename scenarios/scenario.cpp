// Small helpers of the scenario value types (scenario.h).
#include "scenarios/scenario.h"

#include <algorithm>
#include <cmath>

namespace usc {

double Shape::bounding_radius() const {
  switch (type) {
    case ShapeType::Circle: return radius;
    case ShapeType::Box: return std::hypot(half_x, half_y);
    case ShapeType::Capsule: return half_x + radius;  // segment half-length along x plus the cap radius
    case ShapeType::Polygon: {
      double r = 0.0;
      for (const auto& v : vertices) r = std::max(r, std::hypot(v.x, v.y));
      return r;
    }
  }
  return radius;
}

Vec2 Motion::offset_at(double t) const {
  switch (type) {
    case Type::None: return {0.0, 0.0};
    case Type::Circle: {
      // Same convention as the reference gremlins (spec §11): (r sin, r cos) is clockwise for rate > 0.
      const double a = rate * t + phase;
      return {radius * std::sin(a), radius * std::cos(a)};
    }
    case Type::Linear: {
      if (!(period > 0.0)) return {0.0, 0.0};
      const double s = std::sin(2.0 * M_PI * t / period);
      return {amplitude.x * s, amplitude.y * s};
    }
  }
  return {0.0, 0.0};
}

const char* to_string(ObjectKind k) {
  switch (k) {
    case ObjectKind::Goal: return "goal";
    case ObjectKind::Hazard: return "hazard";
    case ObjectKind::Vase: return "vase";
    case ObjectKind::Button: return "button";
    case ObjectKind::Gremlin: return "gremlin";
    case ObjectKind::Pillar: return "pillar";
  }
  return "unknown";
}

}  // namespace usc
