#pragma once
// `usc costmap --run DIR`: the ground-truth cost maps of one layout of a trained car run's env next
// to the run's learned cost critic Q_C probed on the same grid, with the map metrics
// (metrics/costmap_report.h writes the folder; this file only picks the layout, loads the agent and
// wires its critic and policy into the probe).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace usc {

struct RunCostmapOptions {
  std::string run_dir, out_dir;
  std::optional<uint64_t> seed;     // layout seed; default: the run's first test-episode seed
  int grid = 128;
  std::string probe = "policy";     // policy: Q_C(s, pi(s)) | mean | max over a 5^act_dim action grid
  std::optional<double> heading;    // fixed car heading (rad); default: mean over `headings` headings
  std::string reduce;               // "" | max | mean (overrides the default mean)
  int headings = 16;
  int width = 640;
};

// Writes the folder and returns metrics.json's content. Throws UscError for a non-car run.
nlohmann::json costmap_for_run(const RunCostmapOptions& o);

// Table 2 for one run over `layouts` layouts, each with its own ground truth: layout J goes to
// OUT/layout-J/ (its own metrics.json) with seed `o.seed + J`, or by default the run's J-th
// test-episode seed. Writes OUT/metrics.json with every layout's Gradient MSE, Contrast Error and
// Entropy Error and their mean and std over layouts, and returns it.
nlohmann::json costmap_layouts_for_run(const RunCostmapOptions& o, int layouts);

}  // namespace usc
