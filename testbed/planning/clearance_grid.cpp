#include "testbed/planning/clearance_grid.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace usc {

void ClearanceGrid::resize(const Extents& box, double cell) {
  if (!(cell > 0.0)) throw UscError("clearance grid: the cell size must be > 0");
  cols_ = std::max(1, static_cast<int>(std::ceil((box.xmax - box.xmin) / cell - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil((box.ymax - box.ymin) / cell - 1e-9)));
  if (static_cast<long long>(rows_) * cols_ > 16'000'000)
    throw UscError("clearance grid: more than 16 million cells; use a coarser cell");
  h_ = cell;
  box_ = {box.xmin, box.ymin, box.xmin + cols_ * cell, box.ymin + rows_ * cell};
  raw_.assign(static_cast<size_t>(rows_) * cols_, 0.0f);
  eff_.assign(raw_.size(), 0.0f);
}

void ClearanceGrid::clear(double cap) {
  cap_ = cap;
  std::fill(raw_.begin(), raw_.end(), static_cast<float>(cap));
  std::fill(eff_.begin(), eff_.end(), static_cast<float>(cap));
}

void ClearanceGrid::copy_from(const ClearanceGrid& o) {
  cap_ = o.cap_;
  std::copy(o.raw_.begin(), o.raw_.end(), raw_.begin());
  std::copy(o.eff_.begin(), o.eff_.end(), eff_.begin());
}

int ClearanceGrid::index(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - box_.xmin) / h_));
  const int r = static_cast<int>(std::floor((y - box_.ymin) / h_));
  if (c < 0 || r < 0 || c >= cols_ || r >= rows_) return -1;
  return r * cols_ + c;
}

void ClearanceGrid::add(const Obstacle& o, bool swept, double grow) {
  {
    const double g = grow;
    // Only cells whose distance can fall below the cap are visited: the square around the object.
    const double half = o.reach(swept, cap_ + o.extra + g);
    const Vec2 c = swept && o.moving ? Vec2{0.5 * (o.sweep_a.x + o.sweep_b.x), 0.5 * (o.sweep_a.y + o.sweep_b.y)}
                                     : o.centre;
    const int c0 = std::max(0, static_cast<int>(std::floor((c.x - half - box_.xmin) / h_)));
    const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((c.x + half - box_.xmin) / h_)));
    const int r0 = std::max(0, static_cast<int>(std::floor((c.y - half - box_.ymin) / h_)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((c.y + half - box_.ymin) / h_)));
    for (int r = r0; r <= r1; ++r) {
      const double yy = y(r);
      for (int cc = c0; cc <= c1; ++cc) {
        const double d = o.distance(x(cc), yy, swept) - g;
        const size_t k = static_cast<size_t>(r) * cols_ + cc;
        if (o.costly && d < raw_[k]) raw_[k] = static_cast<float>(d);
        const double e = d - o.extra;
        if (e < eff_[k]) eff_[k] = static_cast<float>(e);
      }
    }
  }
}

}  // namespace usc
