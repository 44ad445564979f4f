#pragma once
// `usc sweep collect`: one CSV row per finished item (env, agent or variant, seed, the evaluation's
// mean ± std over episodes, the map metrics when the sweep made cost maps, and beside them what a flat map
// scores on the same layouts), in manifest order.
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace usc {

// The columns of results.csv, in order (usc table reads them by these names).
const std::vector<std::string>& results_columns();

struct CollectReport {
  int rows = 0;
  int missing = 0;     // items without a result yet
  int kept = 0;        // rows taken from the `keep` files (their run folders are gone)
  int foreign = 0;     // rows of the `keep` files whose id this manifest does not have (left out)
  std::string csv;     // the path written
};

// Writes DIR/results.csv atomically. `keep`: earlier results.csv files (a committed copy, say) whose rows
// stand in for items that have no result in DIR, matched by id: a sweep folder lost with its machine and
// re-planned with the same ids then collects to the same table as its finished items land again. A kept
// row must agree with its manifest item (index, env, agent, label, seed, steps) and an id may appear once
// over all the files; otherwise UscError names the file and line. A result in DIR wins over a kept row. The
// flat_* columns may be absent from a kept file (an older build's): they are left empty.
CollectReport collect_sweep(const std::string& dir, const SweepManifest& m,
                            const std::vector<std::string>& keep = {});

}  // namespace usc
