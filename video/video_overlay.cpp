// Overlay maps of the video (video_overlay.h).
#include "video/video_overlay.h"

#include <cmath>
#include <limits>

#include "common/error.h"
#include "testbed/car/car_env.h"
#include "train/critic_map.h"

namespace usc {
namespace {

void finite_range(const Grid& g, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (double v : g.v)
    if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
  if (!std::isfinite(lo)) { lo = 0.0; hi = 1.0; }
  if (hi == lo) hi = lo + 1.0;
}

}  // namespace

OverlayKind parse_overlay(const std::string& s) {
  if (s == "none") return OverlayKind::None;
  if (s == "truth") return OverlayKind::Truth;
  if (s == "critic") return OverlayKind::Critic;
  throw InputError("overlay", "overlay: '" + s + "' is not one of none, truth, critic");
}

VideoOverlay::VideoOverlay(OverlayKind kind, const CarEnv& env, Agent* agent, int grid, int every)
    : kind_(kind), env_(env), agent_(agent), every_(every) {
  if (grid < 2 || grid > 1024) throw InputError("grid", "grid: must be in 2..1024 cells, got " + std::to_string(grid));
  if (every < 1) throw InputError("critic_every", "critic_every: must be >= 1 frame, got " + std::to_string(every));
  if (kind == OverlayKind::Critic && !agent) throw InputError("overlay", "overlay critic: needs --run DIR (a trained cost critic)");
  if (kind == OverlayKind::Critic) {
    CriticMapOptions co;
    co.grid = grid;
    spec_ = critic_map_spec(env.scenario(), co);
  } else {
    spec_ = default_map_spec(env.scenario(), grid);
    spec_.box = arena_extents(env.scenario());
  }
  under_.grid = &map_;
}

bool VideoOverlay::update(int frame) {
  switch (kind_) {
    case OverlayKind::None:
      return false;
    case OverlayKind::Truth: {
      spec_.heading = env_.car_pose().yaw;  // footprint mode: the car as it stands; point mode ignores it
      const bool indicator = env_.scenario().cost_mode == CostMode::Indicator;
      CostMaps m = ground_truth_maps(env_.hazard_field(), spec_, indicator ? kIndicatorMap : kGradedMap);
      map_ = std::move(indicator ? m.indicator : m.graded);
      if (!ranged_) {
        if (indicator) { under_.vmin = 0.0; under_.vmax = 1.0; }
        else finite_range(map_, under_.vmin, under_.vmax);
      }
      break;
    }
    case OverlayKind::Critic:
      if (frame % every_ != 0 && ranged_) return false;
      map_ = agent_cost_map(env_, *agent_, spec_, "policy");
      if (!ranged_) finite_range(map_, under_.vmin, under_.vmax);
      break;
  }
  ranged_ = true;
  return true;
}

}  // namespace usc
