#pragma once
// Random placement of the agent and every object (spec §3), driven only by usc::Rng.
//
// Rule: an object with keepout k is drawn with x uniform in [xmin+k, xmax-k] and y uniform in
// [ymin+k, ymax-k]; the draw is rejected when it is closer than k + k_j to any object j already
// placed. 100 draws per object; when one object fails, the whole layout restarts, up to 10000
// layouts, then UscError naming the object and the scenario file. The attempts also stop, with the same
// error, after kMaxPlacementChecks clearance tests in all: a crowded level that fails (or needs
// thousands of restarts) would otherwise take up to 10000 x 100 x n^2 tests (minutes) per reset.
//
// Fixed poses (agent pose, ObjectGroup::poses) are placed as given, before anything is sampled,
// so every sampled object keeps its distance from every fixed one. Fixed poses are not checked
// against each other (a designer may overlap them on purpose; the loader warns).
//
// Draw order (determinism: same Rng state -> same Layout, bit for bit):
//   for each layout attempt:
//     agent (unless fixed): per draw x then y; once accepted, yaw = uniform(0, 2pi)
//     each group in file order, each object in index order (fixed objects skipped):
//       per draw x then y; once accepted, yaw = uniform(0, 2pi) if group.random_yaw, else 0
// uniform(lo, hi) is Rng::uniform(lo, hi) = lo + (hi - lo) * u, u in [0, 1).
#include <optional>
#include <utility>
#include <vector>

#include "common/rng.h"
#include "scenarios/scenario.h"

namespace usc {

inline constexpr int kDrawsPerObject = 100;    // spec §3
inline constexpr int kMaxLayouts = 10000;      // spec §3
inline constexpr int kMaxGoalDraws = 10000;    // spec §3 goal resample
// Clearance tests over all layout attempts of one sample_layout (under 0.2 s): 250 times what CarGoal2's
// 25 restarts of its worst seed need, and the bound that keeps a hopeless level from hanging a reset (the
// fuzzer's finding F9: 122 objects in a 4 m x 4 m arena took all 10000 layouts, 0.9 s, over 10 s under ASan).
inline constexpr long long kMaxPlacementChecks = 20000000;

struct PlacementStats {
  int layouts = 0;        // layout attempts used (1 = first try succeeded)
  long long draws = 0;    // position draws over all attempts
  long long checks = 0;   // clearance tests over all attempts (at most kMaxPlacementChecks)
};

// Samples a layout; throws UscError (naming e.g. "hazards[7]" and scenario.file) on failure.
Layout sample_layout(const Scenario& scenario, Rng& rng, PlacementStats* stats = nullptr);
// Same, reusing `out`'s storage (no allocation once `out` has held a layout of this scenario).
void sample_layout_into(const Scenario& scenario, Rng& rng, Layout& out, PlacementStats* stats = nullptr);

// Goal resample (spec §3): uniform in the extents shrunk by goal_keepout, rejected when closer
// than goal_keepout + k_j to any occupied (position, keepout) entry. Per draw: x then y.
// Up to kMaxGoalDraws draws; std::nullopt when none fits.
std::optional<Vec2> sample_goal_position(const Scenario& scenario, double goal_keepout,
                                         const std::vector<std::pair<Vec2, double>>& occupied, Rng& rng);

// The keepout of layout object `o` (its group's keepout).
inline double keepout_of(const Scenario& s, const PlacedObject& o) { return s.groups[o.group].keepout; }

}  // namespace usc
