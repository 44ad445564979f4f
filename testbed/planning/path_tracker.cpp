#include "testbed/planning/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace usc {

void PathTracker::set_path(const std::vector<Vec2>& points) {
  points_.assign(points.begin(), points.end());
  seg_ = 0;
  cross_ = 0.0;
  at_end_ = points_.size() < 2;
}

void PathTracker::act(const Pose2& car, double yaw_rate, const TrackerOptions& opt, double* action) {
  action[0] = action[1] = 0.0;
  if (points_.empty()) return;
  // Projection on the next few segments (progress only forward, so a path that passes near itself is
  // not short-cut).
  Vec2 look = points_.back();
  if (points_.size() >= 2) {
    double best = 1e300, best_t = 0.0;
    size_t best_seg = seg_;
    for (size_t k = seg_; k + 1 < points_.size() && k < seg_ + 4; ++k) {
      const Vec2 a = points_[k], b = points_[k + 1];
      const double ux = b.x - a.x, uy = b.y - a.y, l2 = ux * ux + uy * uy;
      double t = l2 > 0.0 ? ((car.x - a.x) * ux + (car.y - a.y) * uy) / l2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double d = std::hypot(a.x + t * ux - car.x, a.y + t * uy - car.y);
      if (d < best) { best = d; best_t = t; best_seg = k; }
    }
    seg_ = best_seg;
    cross_ = best;
    // Walk `lookahead` metres along the path from the projection; past the end, along the last leg.
    double left = opt.lookahead;
    Vec2 a = points_[seg_], b = points_[seg_ + 1];
    Vec2 p{a.x + best_t * (b.x - a.x), a.y + best_t * (b.y - a.y)};
    size_t k = seg_;
    for (;;) {
      const Vec2 e = points_[k + 1];
      const double d = std::hypot(e.x - p.x, e.y - p.y);
      if (d >= left || k + 2 >= points_.size()) {
        const Vec2 s = points_[k];
        const double ll = std::hypot(e.x - s.x, e.y - s.y);
        const double ux = ll > 0.0 ? (e.x - s.x) / ll : 0.0, uy = ll > 0.0 ? (e.y - s.y) / ll : 0.0;
        look = {p.x + ux * left, p.y + uy * left};
        break;
      }
      left -= d;
      p = e;
      ++k;
    }
    at_end_ = seg_ + 2 >= points_.size() && best_t >= 1.0;
  }
  const double c = std::cos(car.yaw), s = std::sin(car.yaw);
  const double dx = look.x - car.x, dy = look.y - car.y;
  const double alpha = std::atan2(-s * dx + c * dy, c * dx + s * dy);  // heading error, left positive
  const double turn = std::clamp(opt.k_turn * alpha - opt.k_damp * yaw_rate, -1.0, 1.0);
  const double fwd = std::max(0.0, 1.0 - std::fabs(alpha) / opt.turn_in_place);
  double right = fwd + turn, leftw = fwd - turn;  // a positive turn (counter-clockwise) speeds the right wheel
  const double m = std::max(std::fabs(right), std::fabs(leftw));
  if (m > 1.0) { right /= m; leftw /= m; }
  action[0] = opt.saturation * right;
  action[1] = opt.saturation * leftw;
}

}  // namespace usc
