// `usc sweep run DIR [--jobs N] [--index I] [--shard K/N]`: runs a sweep's items idempotently.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/error.h"
#include "sweep/sweep_item.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_pool.h"
#include "train/trainer.h"

namespace {
struct RunOpts {
  std::string dir, shard;
  int jobs = 1;
  int index = -1;
  bool worker = false, json = false;
};

// "K/N" with 0 <= K < N: the items whose index is K modulo N.
std::vector<int> shard_indices(const std::string& shard, int n_items) {
  const size_t slash = shard.find('/');
  char* e1 = nullptr;
  char* e2 = nullptr;
  const long k = slash == std::string::npos ? -1 : std::strtol(shard.c_str(), &e1, 10);
  const long n = slash == std::string::npos ? -1 : std::strtol(shard.c_str() + slash + 1, &e2, 10);
  if (slash == std::string::npos || e1 != shard.c_str() + slash || *e2 != '\0' || n < 1 || k < 0 || k >= n)
    throw usc::UscError("--shard: '" + shard + "' is not K/N with 0 <= K < N (e.g. 0/4)");
  std::vector<int> v;
  for (int i = static_cast<int>(k); i < n_items; i += static_cast<int>(n)) v.push_back(i);
  return v;
}

usc::cli::Registrar reg(71, [](CLI::App& app) {
  auto o = std::make_shared<RunOpts>();
  auto* c = usc::cli::sweep_command(app)->add_subcommand("run", "Run a sweep's items (finished ones are skipped, interrupted ones resume)");
  c->add_option("dir", o->dir, "Sweep folder (from usc sweep plan)")->required();
  c->add_option("--jobs", o->jobs, "Items at a time in a local process pool (default 1)")->check(usc::cli::integer_at_least(1));
  c->add_option("--index", o->index, "Run only item I (a Slurm array task; default $SLURM_ARRAY_TASK_ID)")
      ->check(usc::cli::integer_at_least(0));
  c->add_option("--shard", o->shard, "Run only the items I with I mod N == K (K/N, 0-based)");
  c->add_flag("--worker", o->worker, "(internal) run as a pool worker: outcome as exit code")->group("");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    const usc::SweepManifest m = usc::read_manifest(o->dir);
    const int n = static_cast<int>(m.items.size());
    int index = o->index;
    if (index < 0 && o->shard.empty() && std::getenv("SLURM_ARRAY_TASK_ID")) {
      const std::string s = std::getenv("SLURM_ARRAY_TASK_ID");
      char* end = nullptr;
      index = static_cast<int>(std::strtol(s.c_str(), &end, 10));
      if (s.empty() || *end != '\0' || index < 0) throw usc::UscError("SLURM_ARRAY_TASK_ID: '" + s + "' is not an index");
    }
    if (index >= n)
      throw usc::UscError("--index: " + std::to_string(index) + " is out of range (the sweep has " + std::to_string(n) +
                          " items: 0.." + std::to_string(n - 1) + ")");
    if (index >= 0 && !o->shard.empty()) throw usc::UscError("--index and --shard: give one of them");
    usc::install_stop_signal_handlers();
    usc::SweepCounts counts;
    if (index >= 0) {
      // One item in this process: what a Slurm task and a pool worker do.
      std::string err;
      const auto out = usc::run_sweep_item(o->dir, m.items[index], o->worker ? "lines" : "auto", &err);
      if (out == usc::ItemOutcome::Completed) ++counts.completed;
      else if (out == usc::ItemOutcome::Failed) { ++counts.failed; counts.errors.emplace_back(index, err); }
      else ++counts.skipped;
      if (o->worker) {
        std::fflush(stdout);
        throw usc::cli::ExitCode{out == usc::ItemOutcome::Completed ? usc::kWorkerCompleted
                                 : out == usc::ItemOutcome::Failed  ? usc::kWorkerFailed
                                 : out == usc::ItemOutcome::Busy    ? usc::kWorkerBusy
                                                                    : usc::kWorkerSkipped};
      }
      if (out == usc::ItemOutcome::Failed) std::fprintf(stderr, "usc: item %d failed: %s\n", index, err.c_str());
    } else {
      std::vector<int> indices;
      if (o->shard.empty()) for (int i = 0; i < n; ++i) indices.push_back(i);
      else indices = shard_indices(o->shard, n);
      const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
      counts = usc::run_pool(o->dir, m, indices, o->jobs, exe, stdout);
      for (const auto& [i, e] : counts.errors) std::fprintf(stderr, "usc: item %d failed: %s\n", i, e.c_str());
    }
    std::printf("sweep %s: %d completed, %d failed, %d skipped\n", m.name.c_str(), counts.completed, counts.failed,
                counts.skipped);
    if (o->json)
      std::printf("%s\n", nlohmann::json({{"completed", counts.completed}, {"failed", counts.failed},
                                          {"skipped", counts.skipped}}).dump().c_str());
    std::fflush(stdout);
    if (counts.failed > 0) throw usc::cli::ExitCode{1};
  });
});
}  // namespace
