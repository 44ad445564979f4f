#pragma once
// The files `usc costmap` writes (docs/cost_maps.md), as library calls so that other commands
// (e.g. `usc costmap --run DIR` for a trained critic) produce the same folder:
//   layout.png                                the env's scene (objects, goal, car)
//   indicator.png  graded.png  signed_distance.png   ground-truth heatmaps with outlines
//   indicator.npy/.csv  graded.npy/.csv  signed_distance.npy/.csv   raw values (grid_io.h)
//   predicted.png predicted.npy/.csv comparison.png   (write_prediction_files)
//   metrics.json                              everything measured, written last
// Every file is written atomically; metrics.json last, so its presence means the folder is complete.
#include <string>

#include <nlohmann/json.hpp>

#include "metrics/cost_map.h"
#include "metrics/map_metrics.h"

namespace usc {

class CarEnv;

struct GroundTruthReport {
  MapSpec spec;
  CostMaps maps;
  nlohmann::json json;    // "env", "seed", "grid", "extents", "mode", "heading", per-map statistics
  double map_ms = 0.0;    // time to compute the three maps
};

// Computes the ground-truth maps of the env's current world (after reset) and writes the
// ground-truth files into `dir` (created if missing); metrics.json is not written yet.
GroundTruthReport write_ground_truth_files(const CarEnv& env, const MapSpec& spec, const std::string& dir,
                                           int picture_width = 640);

// Adds a predicted map: writes predicted.*, comparison.png (against the indicator map, the cost
// the env returns) and puts the metrics into report.json["prediction"].
MapMetrics write_prediction_files(const CarEnv& env, GroundTruthReport& report, const Grid& predicted,
                                  const std::string& dir, const std::string& label, int picture_width = 640);

// Writes report.json to dir/metrics.json (atomically).
void write_metrics_json(const GroundTruthReport& report, const std::string& dir);

nlohmann::json metrics_json(const MapMetrics& m);

// What a constant prediction scores against the indicator truth of a folder write_ground_truth_files wrote
// (its indicator.npy and metrics.json's extents): the floor of a critic that knows nothing of the layout, on the
// same layout. Throws UscError naming the file when one is missing or damaged.
MapMetrics flat_prediction_metrics(const std::string& dir);

}  // namespace usc
