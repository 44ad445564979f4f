#include "testbed/planning/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace usc {

void PathTracker::set_path(const std::vector<Vec2>& points) {
  points_.assign(points.begin(), points.end());
  cum_.resize(points_.size());
  for (size_t k = 0; k < points_.size(); ++k)
    cum_[k] = k == 0 ? 0.0 : cum_[k - 1] + std::hypot(points_[k].x - points_[k - 1].x, points_[k].y - points_[k - 1].y);
  seg_ = 0;
  spin_ = 0;
  cross_ = progress_ = 0.0;
  at_end_ = points_.size() < 2;
}

double PathTracker::start_heading_error(const Pose2& car, double lookahead) const {
  if (points_.size() < 2) return 0.0;
  // The point `lookahead` metres along the path from its start.
  Vec2 p = points_.back();
  for (size_t k = 1; k < points_.size(); ++k)
    if (cum_[k] >= lookahead) {
      const double u = (lookahead - cum_[k - 1]) / std::max(1e-12, cum_[k] - cum_[k - 1]);
      p = {points_[k - 1].x + u * (points_[k].x - points_[k - 1].x), points_[k - 1].y + u * (points_[k].y - points_[k - 1].y)};
      break;
    }
  const double c = std::cos(car.yaw), s = std::sin(car.yaw), dx = p.x - car.x, dy = p.y - car.y;
  return std::atan2(-s * dx + c * dy, c * dx + s * dy);
}

double PathTracker::arc_clearance(const Pose2& car, double turn, double pivot) const {
  const double c = std::cos(car.yaw), s = std::sin(car.yaw);
  const double px = car.x - pivot * c, py = car.y - pivot * s;
  const int n = std::max(2, static_cast<int>(std::ceil(std::fabs(turn) / 0.12)));
  double worst = 1e300;
  for (int i = 1; i <= n; ++i) {
    const double a = car.yaw + turn * i / n;
    const int k = guard_->index(px + pivot * std::cos(a), py + pivot * std::sin(a));
    worst = std::min(worst, k < 0 ? guard_->cap() : static_cast<double>(guard_->effective(k)));
  }
  return worst;
}

void PathTracker::act(const Pose2& car, double yaw_rate, const TrackerOptions& opt, double* action,
                      double max_forward) {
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
    progress_ = cum_[seg_] + best_t * (cum_[seg_ + 1] - cum_[seg_]);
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
  double alpha = std::atan2(-s * dx + c * dy, c * dx + s * dy);  // heading error, left positive
  spinning_ = std::fabs(alpha) > opt.turn_in_place;
  if (std::fabs(alpha) <= opt.turn_in_place) {
    spin_ = 0;
  } else if (guard_) {
    // A turn in place: the way round whose arc keeps clear (decided once per turn, then kept).
    if (spin_ == 0) {
      const int short_way = alpha > 0.0 ? 1 : -1;
      const double other = alpha - short_way * 2.0 * M_PI;
      const double a = arc_clearance(car, alpha, opt.spin_pivot), b = arc_clearance(car, other, opt.spin_pivot);
      if (a < opt.spin_clear && b < opt.spin_clear) {
        // Neither way round is clear: move straight, back or ahead, to where the turn has more room.
        double best = std::max(a, b);
        int dir = 0;
        for (int d : {-1, 1})
          for (int step = 1; step <= 4; ++step) {  // up to 0.24 m: room may lie beyond the next few cm
            const double dist = d * 0.06 * step;
            const Pose2 moved{car.x + dist * std::cos(car.yaw), car.y + dist * std::sin(car.yaw), car.yaw};
            const int k = guard_->index(moved.x, moved.y);
            if (k >= 0 && guard_->effective(k) < opt.spin_clear) break;  // the centre itself would not be clear
            const double m = std::max(arc_clearance(moved, alpha, opt.spin_pivot), arc_clearance(moved, other, opt.spin_pivot));
            if (m > best + 1e-3) { best = m; dir = d; }
          }
        if (dir != 0) {
          action[0] = action[1] = 0.5 * dir * opt.saturation;
          return;
        }
      }
      spin_ = (a >= opt.spin_clear || a >= b) ? short_way : -short_way;
    }
    if ((spin_ > 0) != (alpha > 0.0)) alpha += spin_ * 2.0 * M_PI;
  }
  const double turn = std::clamp(opt.k_turn * alpha - opt.k_damp * yaw_rate, -1.0, 1.0);
  const double fwd = std::clamp(1.0 - std::fabs(alpha) / opt.turn_in_place, 0.0, std::max(0.0, max_forward));
  double right = fwd + turn, leftw = fwd - turn;  // a positive turn (counter-clockwise) speeds the right wheel
  const double m = std::max(std::fabs(right), std::fabs(leftw));
  if (m > 1.0) { right /= m; leftw /= m; }
  action[0] = opt.saturation * right;
  action[1] = opt.saturation * leftw;
}

}  // namespace usc
