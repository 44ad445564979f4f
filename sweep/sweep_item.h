#pragma once
// One item of a sweep, run idempotently into DIR/runs/<id>/: train (or resume from the last good
// checkpoint), evaluate, cost maps over the item's layouts, then an atomic result.json. A finished
// item is skipped; a failed one leaves error.json (and is retried by the next run). An item is
// locked while it runs (flock on runs/<id>/.lock), so two workers never run the same item.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "sweep/sweep_plan.h"

namespace usc {

enum class ItemOutcome { Completed, Failed, Skipped, Busy };
const char* to_string(ItemOutcome o);

struct ItemPaths {
  std::string dir;      // DIR/runs/<id>
  std::string run;      // the training run folder: DIR/runs/<id>/run
  std::string result;   // result.json
  std::string error;    // error.json
  std::string lock;     // .lock
  std::string log;      // log.txt (the worker's output under a pool)
};
ItemPaths item_paths(const std::string& sweep_dir, const SweepItem& it);

// The reverse: the label in the result.json of the item whose `run` folder `run_dir` is, or "" when the run is not
// a finished sweep item (no result.json beside it, or none readable).
std::string item_label_of_run(const std::string& run_dir);

// Runs one item. `progress` is the training progress mode (auto/lines/none). Errors of the item are
// caught and recorded (Failed); only a stop request (SIGINT/SIGTERM) propagates as UscError, after
// the trainer has written its checkpoint.
ItemOutcome run_sweep_item(const std::string& sweep_dir, const SweepItem& it, const std::string& progress,
                           std::string* error_text = nullptr);

// True when another process holds the item's lock right now.
bool item_is_running(const ItemPaths& p);

// Cost maps for a finished item planned without them (a grid whose Table 2 maps come after its runs): `layouts`
// layouts at grid x grid into runs/<id>/costmap/, exactly as an item with a costmap: block makes them, added to
// its result.json (rewritten atomically) with "costmap_added": true, under the item's lock. Returns the added
// "costmap" section, or nothing (and changes nothing) for an item without a result, one running, one that has
// maps already, or one not on a car level.
std::optional<nlohmann::json> add_item_costmaps(const std::string& sweep_dir, const SweepItem& it, int layouts,
                                                int grid);

}  // namespace usc
