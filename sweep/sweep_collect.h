#pragma once
// `usc sweep collect`: one CSV row per finished item (env, agent or variant, seed, the evaluation's
// mean ± std over episodes, the map metrics when the sweep made cost maps), in manifest order.
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace usc {

// The columns of results.csv, in order (usc table reads them by these names).
const std::vector<std::string>& results_columns();

struct CollectReport {
  int rows = 0;
  int missing = 0;     // items without a result yet
  std::string csv;     // the path written
};

// Writes DIR/results.csv atomically.
CollectReport collect_sweep(const std::string& dir, const SweepManifest& m);

}  // namespace usc
