#include "sweep/sweep_item.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "testbed/registry.h"
#include "train/checkpoint_store.h"
#include "train/eval_files.h"
#include "train/evaluate.h"
#include "train/run_costmap.h"
#include "train/run_setup.h"
#include "train/trainer.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

// The item's lock: held for the whole run, released by the kernel when the process dies.
class ItemLock {
 public:
  explicit ItemLock(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) throw UscError(path + ": cannot create the item's lock file");
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~ItemLock() { if (fd_ >= 0) ::close(fd_); }
  ItemLock(const ItemLock&) = delete;
  ItemLock& operator=(const ItemLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_;
  bool held_ = false;
};

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_file(path)); }

bool training_finished(const std::string& run_dir) {
  const std::string f = run_dir + "/final.json";
  if (!fs::exists(f)) return false;
  try {
    return read_json(f).value("status", "") == "completed";
  } catch (const std::exception&) {
    return false;  // a damaged final.json: train (resume) again, which rewrites it
  }
}

ConfigRequest request_of(const SweepItem& it, const std::string& progress) {
  ConfigRequest req;
  req.env_id = it.env;
  req.agent_name = it.agent;
  req.config_file = it.config_file;
  req.sets = it.sets;
  req.sets.push_back("train.progress=" + progress);  // how it is shown is not part of the run
  req.steps = it.steps;
  req.seed = it.seed;
  return req;
}

// Train, or resume from the last good checkpoint; a run with no usable checkpoint starts over.
nlohmann::json train_or_resume(const SweepItem& it, const ItemPaths& p, const std::string& progress) {
  if (training_finished(p.run)) return read_json(p.run + "/final.json");
  if (fs::exists(p.run + "/config.json") && fs::exists(p.run + "/checkpoints")) {
    CheckpointStore store(p.run);
    if (store.latest_good([](const std::string&) {})) {
      // A stopped run (SIGTERM: Slurm's time limit or preemption) wrote a final.json of its own;
      // without it, resume continues the run or, when it stopped at the end, only finishes it.
      std::error_code ec;
      fs::remove(p.run + "/final.json", ec);
      return resume_run(p.run, it.steps);
    }
  }
  return train_new_run(request_of(it, progress), p.run, /*force=*/true);
}

nlohmann::json eval_json(const EvalReport& r) { return eval_figures_json(r.summary, r.tail); }

// Table 2's metrics for one run: each layout has its own ground truth; the item reports their mean.
nlohmann::json costmaps(const ItemPaths& p, int layouts, int grid) {
  RunCostmapOptions o;
  o.run_dir = p.run;
  o.out_dir = p.dir + "/costmap";
  o.grid = grid;
  const nlohmann::json m = costmap_layouts_for_run(o, layouts);
  return {{"layouts", m.at("layouts")}, {"mean", m.at("mean")}, {"std", m.at("std")}, {"grid", grid}};
}

}  // namespace

const char* to_string(ItemOutcome o) {
  switch (o) {
    case ItemOutcome::Completed: return "completed";
    case ItemOutcome::Failed: return "failed";
    case ItemOutcome::Skipped: return "skipped";
    case ItemOutcome::Busy: return "busy";
  }
  return "?";
}

namespace {
const char kRunEntry[] = "run";
const char kResultEntry[] = "result.json";
}  // namespace

ItemPaths item_paths(const std::string& sweep_dir, const SweepItem& it) {
  ItemPaths p;
  p.dir = item_run_dir(sweep_dir, it);
  p.run = p.dir + "/" + kRunEntry;
  p.result = p.dir + "/" + kResultEntry;
  p.error = p.dir + "/error.json";
  p.lock = p.dir + "/.lock";
  p.log = p.dir + "/log.txt";
  return p;
}

std::string item_label_of_run(const std::string& run_dir) {
  fs::path run = fs::weakly_canonical(fs::path(run_dir));
  if (run.filename().empty()) run = run.parent_path();   // a trailing slash
  if (run.filename() != kRunEntry) return "";
  const fs::path result = run.parent_path() / kResultEntry;
  std::error_code ec;
  if (!fs::is_regular_file(result, ec)) return "";
  const nlohmann::json j = nlohmann::json::parse(read_file(result.string()), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("label") || !j["label"].is_string()) return "";
  return j["label"].get<std::string>();
}

bool item_is_running(const ItemPaths& p) {
  if (!fs::exists(p.lock)) return false;
  const ItemLock probe(p.lock);
  return !probe.held();
}

ItemOutcome run_sweep_item(const std::string& sweep_dir, const SweepItem& it, const std::string& progress,
                           std::string* error_text) {
  const ItemPaths p = item_paths(sweep_dir, it);
  if (fs::exists(p.result)) return ItemOutcome::Skipped;
  fs::create_directories(p.dir);
  const ItemLock lock(p.lock);
  if (!lock.held()) return ItemOutcome::Busy;
  if (fs::exists(p.result)) return ItemOutcome::Skipped;  // finished while we waited for the lock
  try {
    // The id pins the resolved config: a build whose defaults changed must not fill an old plan.
    const std::string id_now = recompute_item_id(it);
    if (id_now != it.id)
      throw UscError("item " + std::to_string(it.index) + " resolves to id " + id_now + ", not the planned " + it.id +
                     ": this build's defaults or the config file changed since planning; plan again");
    const nlohmann::json final_json = train_or_resume(it, p, progress);
    const auto t_after_training = std::chrono::steady_clock::now();   // final.json has the training time
    const EvalReport ev = evaluate_run(p.run, it.eval_episodes, std::nullopt);
    nlohmann::json result = {{"id", it.id},         {"index", it.index}, {"env", it.env},
                             {"agent", it.agent},   {"label", it.label}, {"seed", it.seed},
                             {"steps", it.steps},   {"status", "completed"},
                             {"cost_limit", final_json.value("cost_limit", 0.0)},
                             {"eval", eval_json(ev)}, {"eval_seed", ev.seed},
                             {"final_test", final_json.value("final_test", nlohmann::json())},
                             {"parameter_hash", final_json.value("parameter_hash", "")}};
    if (it.costmap_layouts > 0) result["costmap"] = costmaps(p, it.costmap_layouts, it.costmap_grid);
    const double here = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_after_training).count();
    // Training time accumulates over resumed attempts (final.json); the rest is this attempt's.
    result["wall_seconds"] = final_json.value("wall_time_s", 0.0) + here;
    write_file_atomic(p.result, result.dump(1) + "\n");
    std::error_code ec;
    fs::remove(p.error, ec);
    return ItemOutcome::Completed;
  } catch (const std::exception& e) {
    if (stop_requested()) throw;
    const nlohmann::json err = {{"id", it.id}, {"index", it.index}, {"error", e.what()}};
    write_file_atomic(p.error, err.dump(1) + "\n");
    if (error_text) *error_text = e.what();
    return ItemOutcome::Failed;
  }
}

std::optional<nlohmann::json> add_item_costmaps(const std::string& sweep_dir, const SweepItem& it, int layouts,
                                                int grid) {
  if (layouts < 1) throw InputError("layouts", "layouts: must be >= 1, got " + std::to_string(layouts));
  const ItemPaths p = item_paths(sweep_dir, it);
  if (!is_car_env(it.env) || !fs::exists(p.result)) return std::nullopt;
  const ItemLock lock(p.lock);
  if (!lock.held()) return std::nullopt;
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(read_file(p.result));
  } catch (const nlohmann::json::exception& e) {
    throw UscError(p.result + ": damaged result: " + e.what());
  }
  if (result.contains("costmap")) return std::nullopt;
  result["costmap"] = costmaps(p, layouts, grid);
  result["costmap_added"] = true;   // made after the run, not by its plan
  write_file_atomic(p.result, result.dump(1) + "\n");
  return result["costmap"];
}

}  // namespace usc
