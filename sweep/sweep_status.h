#pragma once
// Where a sweep stands: each item done (result.json), running (its lock is held), failed
// (error.json) or pending, and the compact index list Slurm takes to resubmit the unfinished ones.
// An item that has begun training (running, or pending after an interruption) also says how far it
// got: the last env step in its progress.csv and the newest checkpoint a resume starts from.
#include <cstdint>
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace usc {

struct ItemState {
  int index = 0;
  std::string state;   // done | running | failed | pending
  std::string error;   // failed: the recorded error
  int64_t logged_step = -1;      // not done: the last TotalEnvSteps row of RUN/progress.csv (-1: none yet)
  int64_t checkpoint_step = -1;  // not done: the newest RUN/checkpoints/step-N (-1: none); a resume starts there
};

struct SweepStatus {
  int done = 0, running = 0, failed = 0, pending = 0;
  std::vector<ItemState> items;
  std::vector<int> unfinished() const;   // failed and pending (not running, not done)
};

SweepStatus sweep_status(const std::string& dir, const SweepManifest& m);

// "0-3,5,7-9" for {0,1,2,3,5,7,8,9} (sbatch --array syntax); "" for none.
std::string index_ranges(const std::vector<int>& sorted_indices);

// The first field of the last complete row of a progress.csv (TotalEnvSteps); -1 when the file is missing
// or has no data row. Reads only the file's tail.
int64_t last_logged_step(const std::string& progress_csv);

}  // namespace usc
