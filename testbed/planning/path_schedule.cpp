#include "testbed/planning/path_schedule.h"

#include <algorithm>
#include <cmath>

namespace usc {

void PathSchedule::resize(const ScheduleOptions& opt, int max_movers) {
  opt_ = opt;
  opt_.horizon = std::max(1, opt_.horizon);
  opt_.max_samples = std::max(2, opt_.max_samples);
  stride_ = static_cast<size_t>(opt_.max_samples);
  movers_.assign(static_cast<size_t>(std::max(0, max_movers)), Mover{});
  pts_.reserve(stride_);
  offsets_.assign(static_cast<size_t>(opt_.horizon + 1) * std::max<size_t>(1, movers_.size()), Vec2{});
  near_.assign(stride_, 0);
  raw_.assign(stride_, 0);
  d_.assign(static_cast<size_t>(opt_.horizon + 1) * stride_, kNever);
  n_ = m_ = 0;
  trivial_ = true;
}

bool PathSchedule::build(const std::vector<Vec2>& route, const std::vector<Obstacle>& movers,
                         const Scenario& sc, const Layout& layout, double t0, double s0, int hold_first) {
  t0_ = t0;
  h_ = opt_.horizon;
  n_ = 0;
  trivial_ = true;
  pts_.clear();
  if (route.empty()) return false;
  // Samples every ds along the polyline, the last one at its end.
  double len = 0.0;
  for (size_t k = 1; k < route.size(); ++k)
    len += std::hypot(route[k].x - route[k - 1].x, route[k].y - route[k - 1].y);
  const int inner = static_cast<int>(std::ceil(len / opt_.ds - 1e-9));  // samples before the end
  if (inner + 1 > opt_.max_samples) return false;
  {
    size_t seg = 0;
    double seg_start = 0.0;
    for (int i = 0; i < inner; ++i) {
      const double s = i * opt_.ds;
      while (seg + 2 < route.size()) {
        const double l = std::hypot(route[seg + 1].x - route[seg].x, route[seg + 1].y - route[seg].y);
        if (seg_start + l > s) break;
        seg_start += l;
        ++seg;
      }
      const Vec2 a = route[std::min(seg, route.size() - 1)], b = route[std::min(seg + 1, route.size() - 1)];
      const double l = std::hypot(b.x - a.x, b.y - a.y);
      const double u = l > 0.0 ? std::clamp((s - seg_start) / l, 0.0, 1.0) : 0.0;
      pts_.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
    }
    pts_.push_back(route.back());
  }
  n_ = static_cast<int>(pts_.size());
  length_ = len;

  // The movers, and which samples each can come near at all (its swept region).
  m_ = 0;
  for (const Obstacle& o : movers) {
    if (!o.moving || m_ >= static_cast<int>(movers_.size())) continue;
    Mover& mv = movers_[static_cast<size_t>(m_++)];
    const ObjectGroup& g = sc.groups[o.group];
    mv.shape.set(g.shape, layout.objects[static_cast<size_t>(o.layout_slot)].pose);
    mv.motion = motion_of(g);
    mv.need = o.extra + opt_.margin + o.speed * opt_.slack;
    mv.need0 = o.extra + std::min(opt_.margin, opt_.near_margin);
    mv.sweep = o;
  }
  const int bits = std::min(m_, 64);
  for (int i = 0; i < n_; ++i) {
    uint64_t mask = 0;
    const Vec2 p = pts_[static_cast<size_t>(i)];
    for (int m = 0; m < bits; ++m) {
      const Mover& mv = movers_[static_cast<size_t>(m)];
      if (mv.sweep.distance(p.x, p.y, true) < mv.need) mask |= uint64_t{1} << m;
    }
    near_[static_cast<size_t>(i)] = mask;
    if (mask) trivial_ = false;
  }
  if (m_ > 64) trivial_ = false;
  if (trivial_) return true;

  // Where each mover is at every tick, over what the route needs: crossing it at half speed, and as
  // long again waiting (a gremlin's period is 157 ticks).
  const int H = std::min(opt_.horizon, 2 * n_ + static_cast<int>(std::lround(6.4 / opt_.dt)));
  h_ = H;
  for (int k = 0; k <= H; ++k) {
    Vec2* row = offsets_.data() + static_cast<size_t>(k) * movers_.size();
    for (int m = 0; m < m_; ++m) {
      const Motion& mo = movers_[static_cast<size_t>(m)].motion;
      const Motion* prev = m > 0 ? &movers_[static_cast<size_t>(m - 1)].motion : nullptr;
      // Movers of one group share their motion (gremlins all circle alike): one evaluation for them.
      const bool same = prev && prev->type == mo.type && prev->radius == mo.radius && prev->rate == mo.rate &&
                        prev->phase == mo.phase && prev->amplitude.x == mo.amplitude.x &&
                        prev->amplitude.y == mo.amplitude.y && prev->period == mo.period;
      row[m] = same ? row[m - 1] : mo.offset_at(t0 + k * opt_.dt);
    }
  }

  // Backwards in time: the cost of the quickest safe way to the end from (sample, tick), kNever when
  // unsafe or without a way. A tick costs 1, and near_weight more where a mover can come (so of two ways
  // that arrive together the car takes the one that waits outside the movers' reach). A sample counts as
  // unsafe when it or a neighbour is: the car's place on the route is known to about a sample.
  for (int k = H; k >= 0; --k) {
    uint16_t* row = d_.data() + static_cast<size_t>(k) * stride_;
    const uint16_t* next = k < H ? d_.data() + static_cast<size_t>(k + 1) * stride_ : nullptr;
    for (int i = 0; i < n_; ++i) raw_[static_cast<size_t>(i)] = !near_[static_cast<size_t>(i)] || safe_at(i, k);
    for (int i = 0; i < n_; ++i) {
      const bool ok = raw_[static_cast<size_t>(i)] && (i == 0 || raw_[static_cast<size_t>(i - 1)]) &&
                      (i + 1 >= n_ || raw_[static_cast<size_t>(i + 1)]);
      if (!ok) { row[i] = kNever; continue; }
      if (i == n_ - 1) {
        bool after = true;
        for (int j = 1; j <= opt_.after_end && after && k + j <= H; ++j) after = safe_at(std::max(0, i - j), k + j);
        row[i] = after ? 0 : kNever;
        continue;
      }
      if (!next) { row[i] = kNever; continue; }
      uint16_t best = std::min(next[i], next[i + 1]);
      if (i > 0) best = std::min(best, next[i - 1]);
      const int step = 1 + (near_[static_cast<size_t>(i)] ? opt_.near_weight : 0);
      row[i] = best >= kNever - step ? kNever : static_cast<uint16_t>(best + step);
    }
  }
  const int i0 = sample_of(s0), hold = std::min(std::max(0, hold_first), H);
  for (int k = 0; k < hold; ++k)
    if (!safe_at(i0, k)) return false;
  return at(hold, i0) != kNever;
}

bool PathSchedule::safe_at(int i, int k) const {
  const Vec2 p = pts_[static_cast<size_t>(i)];
  const uint64_t mask = near_[static_cast<size_t>(i)];
  const Vec2* off = offsets_.data() + static_cast<size_t>(k) * movers_.size();
  // What is near in time is known best: the margin and the slack grow from near_margin and 0 now to
  // their full values after ramp seconds.
  const double r = opt_.ramp > 0.0 ? std::min(1.0, k * opt_.dt / opt_.ramp) : 1.0;
  for (int m = 0; m < m_; ++m) {
    if (m < 64 && !(mask >> m & 1)) continue;
    const Mover& mv = movers_[static_cast<size_t>(m)];
    const double need = mv.need0 + r * (mv.need - mv.need0);
    if (mv.shape.closer_than(p.x - off[m].x, p.y - off[m].y, need)) return false;
  }
  return true;
}

int PathSchedule::sample_of(double s) const {
  if (n_ <= 1 || s >= length_ - 0.5 * opt_.ds) return n_ - 1;
  const long i = std::lround(std::max(0.0, s) / opt_.ds);
  return static_cast<int>(std::min<long>(i, n_ - 2));
}

int PathSchedule::tick_of(double t) const { return static_cast<int>(std::lround((t - t0_) / opt_.dt)); }

int PathSchedule::ticks_to_go(double s, double t) const {
  if (n_ == 0) return kNever;
  if (trivial_) return 0;
  const int k = std::max(0, tick_of(t));
  if (k > h_) return kNever;
  return at(k, sample_of(s));
}

bool PathSchedule::safe(double s, double t) const {
  if (n_ == 0) return false;
  if (trivial_) return true;
  const int k = std::max(0, tick_of(t));
  if (k > h_) return false;
  return safe_at(sample_of(s), k);
}

Move PathSchedule::decide(double s, double t) const {
  if (n_ == 0) return Move::Lost;
  if (trivial_) return Move::Ahead;
  const int k = std::max(0, tick_of(t));
  if (k >= h_) return Move::Lost;
  const int i = sample_of(s);
  if (i == n_ - 1) return Move::Ahead;
  const uint16_t ahead = at(k + 1, i + 1), hold = at(k + 1, i), back = i > 0 ? at(k + 1, i - 1) : kNever;
  if (ahead != kNever && ahead <= hold && ahead <= back) return Move::Ahead;
  if (hold != kNever && hold <= back) return Move::Hold;
  if (back != kNever) return Move::Back;
  return Move::Lost;
}

}  // namespace usc
