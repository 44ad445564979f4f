#pragma once
// `usc sweep slurm`: a Slurm job array over a sweep's items. Task i runs
// `usc sweep run DIR --index i`, so the unit of work is the same as the local pool's and a task that
// is requeued or resubmitted resumes its item from the last good checkpoint.
#include <string>

#include "sweep/sweep_plan.h"

namespace usc {

struct SlurmOptions {
  std::string partition;        // "" = the cluster's default
  std::string time = "04:00:00";
  int max_parallel = 0;         // %K throttle (0 = no throttle)
  int cpus_per_task = 1;
  std::string usc_exe;          // absolute path of the usc program the tasks run
  std::string array;            // "" = every item; else an index list ("0-3,7") to (re)submit
};

// The text of DIR/sweep.sbatch.
std::string sbatch_script(const std::string& abs_dir, const SweepManifest& m, const SlurmOptions& o);
// Writes DIR/sweep.sbatch atomically (executable) and returns its path.
std::string write_sbatch(const std::string& dir, const SweepManifest& m, const SlurmOptions& o);
// Runs `sbatch --parsable [--array LIST] FILE`; returns the job id. Throws UscError when sbatch fails.
std::string submit_sbatch(const std::string& file, const std::string& array);

}  // namespace usc
