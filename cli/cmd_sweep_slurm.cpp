// `usc sweep slurm DIR`: writes DIR/sweep.sbatch (a job array, one task per item) and optionally submits it.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_slurm.h"
#include "sweep/sweep_status.h"

namespace {
struct SlurmOpts {
  std::string dir, partition, time = "04:00:00", array;
  int max_parallel = 0, cpus = 1;
  bool submit = false, pending = false, json = false;
};

usc::cli::Registrar reg(74, [](CLI::App& app) {
  auto o = std::make_shared<SlurmOpts>();
  auto* c = usc::cli::sweep_command(app)->add_subcommand("slurm", "Write (and submit) a Slurm job array for a sweep");
  c->add_option("dir", o->dir, "Sweep folder")->required();
  c->add_option("--partition", o->partition, "Slurm partition (default: the cluster's)");
  c->add_option("--time", o->time, "Time limit per task, HH:MM:SS (default 04:00:00)");
  c->add_option("--max-parallel", o->max_parallel, "Tasks running at once (the %K throttle; default: no limit)")
      ->check(usc::cli::integer_at_least(1));
  c->add_option("--cpus-per-task", o->cpus, "CPUs per task (default 1)")->check(usc::cli::integer_at_least(1));
  c->add_flag("--pending", o->pending, "Array over the unfinished items only (to resubmit)");
  c->add_flag("--submit", o->submit, "Call sbatch and print the job id");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    const usc::SweepManifest m = usc::read_manifest(o->dir);
    usc::SlurmOptions so;
    so.partition = o->partition;
    so.time = o->time;
    so.max_parallel = o->max_parallel;
    so.cpus_per_task = o->cpus;
    so.usc_exe = std::filesystem::read_symlink("/proc/self/exe").string();
    if (o->pending) {
      so.array = usc::index_ranges(usc::sweep_status(o->dir, m).unfinished());
      if (so.array.empty()) {
        std::printf("sweep %s: nothing to submit, every item is done or running\n", m.name.c_str());
        if (o->json) std::printf("%s\n", nlohmann::json({{"tasks", 0}}).dump().c_str());
        return;
      }
    }
    const std::string file = usc::write_sbatch(o->dir, m, so);
    std::printf("wrote %s (array %s)\n", file.c_str(), so.array.empty() ? ("0-" + std::to_string(m.items.size() - 1)).c_str()
                                                                         : so.array.c_str());
    nlohmann::json j = {{"sbatch", file}, {"tasks", m.items.size()}};
    if (o->submit) {
      const std::string id = usc::submit_sbatch(file, "");
      std::printf("submitted job %s\n", id.c_str());
      j["job_id"] = id;
    }
    if (o->json) std::printf("%s\n", j.dump().c_str());
  });
});
}  // namespace
