#pragma once
// Planning in space and time along a fixed route (path-velocity decomposition): the route is sampled
// every `ds` metres, time in ticks of `dt` seconds from t0, and for every (sample, tick) the table says
// whether the car's centre there keeps the margin from every moving object (their motion is known
// exactly: Motion::offset_at, as CarWorld and the hazard field move them), and how many ticks the
// quickest safe way to the route's end takes when each tick the car moves one sample ahead, holds or
// moves one back. Built backwards in time once per route; the car then asks, at every step and from
// wherever it actually is, which of the three moves keeps it on a safe way (a feedback policy, so a car
// that is late or early on the route stays safe as long as a safe way remains). Workspaces are sized
// once (resize()): building and asking allocate nothing.
#include <cstdint>
#include <vector>

#include "scenarios/scenario.h"
#include "testbed/hazard/shape2d.h"
#include "testbed/planning/obstacles.h"

namespace usc {

struct ScheduleOptions {
  double ds = 0.06;        // m between route samples (one tick ahead: ds / dt = 0.75 m/s, the car's top speed)
  double dt = 0.08;        // s per tick: two env steps (the car decides every step, rounding to the nearest tick)
  int horizon = 250;       // ticks the table covers at most (20 s); rebuilt before it runs out
  double margin = 0.03;    // m kept beyond each mover's inflation (the footprint's radius for contact)
  double slack = 0.15;     // s of timing error tolerated: a mover is grown by its speed x slack
  double near_margin = 0.02;  // m: the margin now; it and the slack grow to their full values over ramp
  double ramp = 1.0;       // s (what happens soon is predicted best: the car is where it is)
  int max_samples = 1024;  // routes longer than max_samples x ds are not scheduled
  int near_weight = 1;     // extra cost of a tick spent where a mover can come (0: the quickest way only)
  int after_end = 0;       // ticks after arriving during which the car backs down the route's last samples
                           // (one per tick) and must stay safe too (the oracle's back-off after a press)
};

enum class Move : int8_t { Back = -1, Hold = 0, Ahead = 1, Lost = 2 };

class PathSchedule {
 public:
  static constexpr uint16_t kNever = 0xFFFF;

  // Sizes the tables for up to `max_movers` moving objects (allocates; once per level).
  void resize(const ScheduleOptions& opt, int max_movers);
  // The table for `route` (the car's centre line; its last point is where the car scores) from time t0,
  // against the moving obstacles `movers` (collect_obstacles' moving entries; their motion and home pose
  // come from the scenario and the layout). False when the route's start at t0 has no safe way to the end
  // within the horizon (or the route is too long); s0: where the car is along the route at t0, and
  // hold_first: ticks it must first stay there (a turn in place).
  bool build(const std::vector<Vec2>& route, const std::vector<Obstacle>& movers, const Scenario& scenario,
             const Layout& layout, double t0, double s0 = 0.0, int hold_first = 0);
  // The move for a car at arc length s along the route at sim time t; Lost when no safe way remains
  // from there (or t is past the horizon).
  Move decide(double s, double t) const;
  // Cost of the best safe way from (s, t) to the end (its ticks, plus near_weight per tick near a mover);
  // kNever when there is none.
  int ticks_to_go(double s, double t) const;
  bool safe(double s, double t) const;
  // Seconds of table left after t (rebuild when it is short).
  double time_left(double t) const { return t0_ + h_ * opt_.dt - t; }
  int horizon() const { return h_; }  // ticks the last table covers (at most options().horizon)
  bool trivial() const { return trivial_; }  // no mover comes near the route: always Ahead
  int samples() const { return n_; }
  double length() const { return length_; }
  const ScheduleOptions& options() const { return opt_; }
  // The sample positions (for tests and pictures).
  Vec2 sample(int i) const { return pts_[static_cast<size_t>(i)]; }

 private:
  int sample_of(double s) const;
  bool safe_at(int i, int k) const;
  int tick_of(double t) const;
  uint16_t at(int k, int i) const { return d_[static_cast<size_t>(k) * stride_ + static_cast<size_t>(i)]; }

  struct Mover {
    MovingShape shape;   // at its layout pose
    Motion motion;
    double need = 0.0;   // the car's centre keeps this distance from the shape: inflation + margin + speed x slack
    double need0 = 0.0;  // the same now: inflation + near_margin
    Obstacle sweep;      // for the swept-region test
  };
  ScheduleOptions opt_;
  std::vector<Mover> movers_;
  std::vector<Vec2> pts_;
  std::vector<Vec2> offsets_;          // [tick][mover]
  std::vector<uint64_t> near_;         // per sample: bit m set when mover m can come near it (m >= 64: always)
  std::vector<uint16_t> d_;            // [tick][sample]: cost to the end, kNever when unsafe or no way
  std::vector<uint8_t> raw_;           // one tick's safety per sample (workspace)
  size_t stride_ = 0;
  int n_ = 0, m_ = 0, h_ = 0;
  double t0_ = 0.0, length_ = 0.0;
  bool trivial_ = true;
};

}  // namespace usc
