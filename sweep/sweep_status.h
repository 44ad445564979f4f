#pragma once
// Where a sweep stands: each item done (result.json), running (its lock is held), failed
// (error.json) or pending, and the compact index list Slurm takes to resubmit the unfinished ones.
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace usc {

struct ItemState {
  int index = 0;
  std::string state;   // done | running | failed | pending
  std::string error;   // failed: the recorded error
};

struct SweepStatus {
  int done = 0, running = 0, failed = 0, pending = 0;
  std::vector<ItemState> items;
  std::vector<int> unfinished() const;   // failed and pending (not running, not done)
};

SweepStatus sweep_status(const std::string& dir, const SweepManifest& m);

// "0-3,5,7-9" for {0,1,2,3,5,7,8,9} (sbatch --array syntax); "" for none.
std::string index_ranges(const std::vector<int>& sorted_indices);

}  // namespace usc
