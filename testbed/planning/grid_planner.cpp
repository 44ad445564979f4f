#include "testbed/planning/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace usc {
namespace {

// f >= 0 and finite (or +inf): its IEEE bits compare as unsigned integers in the float's order.
uint64_t open_key(float f, int32_t cell) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return (static_cast<uint64_t>(bits) << 32) | static_cast<uint32_t>(cell);
}

int32_t open_cell(uint64_t key) { return static_cast<int32_t>(key & 0xffffffffu); }

}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return "ok";
    case PlanStatus::StartBlocked: return "start blocked";
    case PlanStatus::NoPath: return "no path";
    case PlanStatus::OutsideGrid: return "outside the grid";
  }
  return "?";
}

void GridPlanner::ensure(int n) {
  if (static_cast<int>(g_.size()) >= n) return;
  g_.assign(static_cast<size_t>(n), 0.0f);
  parent_.assign(g_.size(), -1);
  seen_.assign(g_.size(), 0);
  closed_.assign(g_.size(), 0);
  open_.reserve(g_.size() * 8 + 16);
  cells_.reserve(g_.size());
  cell_min_.reserve(g_.size());
  stamp_ = 0;
}

bool GridPlanner::line_free(const ClearanceGrid& grid, Vec2 a, Vec2 b, float threshold,
                            const std::vector<float>* weight, float max_weight) const {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.34 * grid.cell()))));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const int k = grid.index(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
    if (k < 0 || grid.effective(k) < threshold) return false;
    if (weight && (*weight)[static_cast<size_t>(k)] > max_weight) return false;
  }
  return true;
}

int GridPlanner::reachable(const ClearanceGrid& grid, Vec2 start, double margin, std::vector<uint8_t>& flags) {
  const int n = grid.size();
  ensure(n);
  flags.assign(static_cast<size_t>(n), 0);
  const int s = grid.index(start.x, start.y);
  if (s < 0 || grid.effective(s) < margin) return 0;
  cells_.clear();
  cells_.push_back(s);
  flags[static_cast<size_t>(s)] = 1;
  int count = 0;
  const int cols = grid.cols(), rows = grid.rows();
  while (!cells_.empty()) {
    const int k = cells_.back();
    cells_.pop_back();
    ++count;
    const int r = k / cols, c = k % cols;
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : nb) {
      const int rr = r + d[0], cc = c + d[1];
      if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
      const int j = rr * cols + cc;
      if (flags[static_cast<size_t>(j)] || grid.effective(j) < margin) continue;
      flags[static_cast<size_t>(j)] = 1;
      cells_.push_back(j);
    }
  }
  return count;
}

PlanStatus GridPlanner::plan(const ClearanceGrid& grid, Vec2 start, const PlanTarget& target,
                             const PlanOptions& opt, Path& out) {
  out.points.clear();
  out.length = out.blocked_length = 0.0;
  const int n = grid.size();
  ensure(n);
  const int s = grid.index(start.x, start.y);
  if (s < 0) return PlanStatus::OutsideGrid;
  const float margin = static_cast<float>(opt.margin);
  if (grid.effective(s) < margin && !opt.escape) return PlanStatus::StartBlocked;
  if (++stamp_ == 0) {  // wrapped: clear the stamps once
    std::fill(seen_.begin(), seen_.end(), 0u);
    std::fill(closed_.begin(), closed_.end(), 0u);
    stamp_ = 1;
  }
  const int cols = grid.cols(), rows = grid.rows();
  const double h = grid.cell();
  auto heuristic = [&](int k) {
    const double dx = grid.x(k % cols) - target.centre.x, dy = grid.y(k / cols) - target.centre.y;
    return static_cast<float>(opt.heuristic_weight * std::max(0.0, std::sqrt(dx * dx + dy * dy) - target.reach));
  };
  const int target_cell = grid.index(target.centre.x, target.centre.y);  // a point target (reach 0) too
  auto at_target = [&](int k) {
    if (k == target_cell && grid.effective(k) >= margin) return true;
    const double dx = grid.x(k % cols) - target.centre.x, dy = grid.y(k / cols) - target.centre.y;
    return dx * dx + dy * dy <= target.reach * target.reach && grid.effective(k) >= margin;
  };
  const std::vector<float>* weight = opt.weight && static_cast<int>(opt.weight->size()) == n ? opt.weight : nullptr;
  auto step_cost = [&](int j, double len) {
    if (weight) len *= (*weight)[static_cast<size_t>(j)];
    const float e = grid.effective(j);
    if (e < margin) return len * opt.escape_penalty;
    if (opt.soft_range > 0.0 && e < margin + opt.soft_range)
      return len * (1.0 + opt.soft_weight * (margin + opt.soft_range - e) / opt.soft_range);
    return len;
  };
  open_.clear();
  g_[static_cast<size_t>(s)] = 0.0f;
  parent_[static_cast<size_t>(s)] = -1;
  seen_[static_cast<size_t>(s)] = stamp_;
  open_.push_back(open_key(heuristic(s), s));
  const auto cmp = std::greater<uint64_t>();
  int goal = -1;
  const int dr[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dc[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), cmp);
    const int k = open_cell(open_.back());
    open_.pop_back();
    if (closed_[static_cast<size_t>(k)] == stamp_) continue;
    closed_[static_cast<size_t>(k)] = stamp_;
    if (at_target(k) || (k == s && std::hypot(start.x - target.centre.x, start.y - target.centre.y) <= target.reach)) {
      goal = k;
      break;
    }
    const int r = k / cols, c = k % cols;
    const bool k_free = grid.effective(k) >= margin;
    for (int m = 0; m < 8; ++m) {
      const int rr = r + dr[m], cc = c + dc[m];
      if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
      const int j = rr * cols + cc;
      if (closed_[static_cast<size_t>(j)] == stamp_) continue;
      const bool j_free = grid.effective(j) >= margin;
      if (!j_free && !opt.escape) continue;
      if (m >= 4 && k_free) {  // no corner cutting between two blocked cells
        const bool a = grid.effective(r * cols + cc) >= margin, b = grid.effective(rr * cols + c) >= margin;
        if ((!a || !b) && !opt.escape) continue;
      }
      const double len = m >= 4 ? h * M_SQRT2 : h;
      const float gj = g_[static_cast<size_t>(k)] + static_cast<float>(step_cost(j, len));
      if (seen_[static_cast<size_t>(j)] == stamp_ && g_[static_cast<size_t>(j)] <= gj) continue;
      seen_[static_cast<size_t>(j)] = stamp_;
      g_[static_cast<size_t>(j)] = gj;
      parent_[static_cast<size_t>(j)] = k;
      open_.push_back(open_key(gj + heuristic(j), j));
      std::push_heap(open_.begin(), open_.end(), cmp);
    }
  }
  if (goal < 0) return PlanStatus::NoPath;

  // The grid path, target end first, with the smallest effective clearance of each cell.
  cells_.clear();
  for (int k = goal; k >= 0; k = parent_[static_cast<size_t>(k)]) cells_.push_back(k);
  std::reverse(cells_.begin(), cells_.end());
  auto centre = [&](int k) { return Vec2{grid.x(k % cols), grid.y(k / cols)}; };
  // String pulling: from each anchor, the farthest cell seen in a straight line that keeps the clearance
  // of the cells it replaces (or the margin plus the soft range, whichever is less).
  out.points.push_back(start);
  const float want = static_cast<float>(opt.margin + opt.soft_range);
  size_t i = 0;
  Vec2 anchor = start;
  while (i + 1 < cells_.size()) {
    size_t best = i + 1;
    float worst = std::min(grid.effective(cells_[i]), grid.effective(cells_[i + 1]));
    auto w = [&](size_t j) { return weight ? (*weight)[static_cast<size_t>(cells_[j])] : 0.0f; };
    float heaviest = std::max(w(i), w(i + 1));
    for (size_t j = i + 2; j < cells_.size(); ++j) {
      worst = std::min(worst, grid.effective(cells_[j]));
      heaviest = std::max(heaviest, w(j));
      const float need = std::max(margin, std::min(want, worst));
      if (grid.effective(cells_[j]) < margin || !line_free(grid, anchor, centre(cells_[j]), need, weight, heaviest))
        break;
      best = j;
    }
    anchor = centre(cells_[best]);
    out.points.push_back(anchor);
    i = best;
  }
  // The last leg runs straight at the target and stops where the car first reaches it.
  if (out.points.size() >= 2) {
    const Vec2 prev = out.points[out.points.size() - 2];
    const double dx = prev.x - target.centre.x, dy = prev.y - target.centre.y, d = std::hypot(dx, dy);
    if (d > target.reach) {
      const Vec2 end{target.centre.x + dx / d * target.reach, target.centre.y + dy / d * target.reach};
      if (line_free(grid, prev, end, margin)) out.points.back() = end;
    }
  }
  for (size_t k = 1; k < out.points.size(); ++k)
    out.length += std::hypot(out.points[k].x - out.points[k - 1].x, out.points[k].y - out.points[k - 1].y);
  for (size_t k = 1; k < cells_.size(); ++k)
    if (grid.effective(cells_[k]) < margin) out.blocked_length += h;
  return PlanStatus::Ok;
}

}  // namespace usc
