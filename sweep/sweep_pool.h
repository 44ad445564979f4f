#pragma once
// The local process pool of `usc sweep run --jobs N`: each pending item runs in a worker process
// (`usc sweep run DIR --index I --worker`, output to runs/<id>/log.txt), at most N at a time, with
// one progress line per running item. Workers die with the pool (PR_SET_PDEATHSIG), so a killed
// sweep leaves only checkpoints behind, and running it again resumes each item.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sweep/sweep_plan.h"

namespace usc {

struct SweepCounts {
  int completed = 0, failed = 0, skipped = 0;
  std::vector<std::pair<int, std::string>> errors;  // (index, error) of the failed items
};

// Exit codes of a worker (the pool maps them back to outcomes).
enum WorkerExit : int { kWorkerCompleted = 0, kWorkerFailed = 1, kWorkerSkipped = 10, kWorkerBusy = 11 };

// Runs `indices` of the manifest with `jobs` workers. `usc_exe` is the program to start (normally
// /proc/self/exe). A stop request (SIGINT/SIGTERM) is passed on to the workers, which checkpoint.
SweepCounts run_pool(const std::string& dir, const SweepManifest& m, const std::vector<int>& indices, int jobs,
                     const std::string& usc_exe, std::FILE* out);

}  // namespace usc
