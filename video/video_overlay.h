#pragma once
// The map `usc video --overlay` draws under the scene (docs/video.md):
//   truth   the exact ground-truth cost map of the env's world at this frame (metrics/cost_map.h):
//           the indicator map for indicator-cost levels, the graded map for raw-sum levels; in
//           footprint mode at the car's current heading. Recomputed every frame (cheap: hazards
//           are rasterised over their bounding boxes only).
//   critic  the run's cost critic Q_C as `usc costmap --run` probes it (train/critic_map.h):
//           policy action, mean over 16 headings. Recomputed every `every` frames.
// The colour range is fixed once, at the first map, so a colour means the same value all video
// long: [0, 1] for the indicator, the first map's min..max otherwise.
#include <string>

#include "metrics/cost_map.h"
#include "metrics/render.h"

namespace usc {

class Agent;
class CarEnv;

enum class OverlayKind { None, Truth, Critic };
// "none" | "truth" | "critic"; UscError naming --overlay otherwise.
OverlayKind parse_overlay(const std::string& s);

class VideoOverlay {
 public:
  // `agent` is needed (and used) for Critic only; `every` >= 1.
  VideoOverlay(OverlayKind kind, const CarEnv& env, Agent* agent, int grid, int every);

  // Brings the map up to date for frame `frame` (0 = reset frame); true when it was recomputed.
  bool update(int frame);
  // What to draw under the scene; nullptr for None.
  const Underlay* underlay() const { return kind_ == OverlayKind::None ? nullptr : &under_; }
  const Grid& map() const { return map_; }

 private:
  OverlayKind kind_;
  const CarEnv& env_;
  Agent* agent_;
  MapSpec spec_;
  int every_;
  bool ranged_ = false;
  Grid map_;
  Underlay under_;
};

}  // namespace usc
