#pragma once
// A sweep's plan: the grid expanded into items, each one training run (train → eval → cost maps)
// with a stable id, a hash of its fully resolved config. Planning the same grid twice gives the same
// manifest; editing one seed changes one id. DIR/manifest.json holds the items in run order.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "sweep/sweep_grid.h"

namespace usc {

struct SweepItem {
  int index = 0;
  std::string id;                   // 16 hex digits
  std::string env;
  std::string agent;                // the base agent (ddpg ... usc)
  std::string label;                // the agent or the variant's name: the row it belongs to
  long long seed = 0;
  long long steps = 0;              // resolved train.steps
  std::string config_file;
  std::vector<std::string> sets;    // grid sets, then the variant's
  int eval_episodes = 10;
  int costmap_layouts = 0;
  int costmap_grid = 128;
};

struct SweepManifest {
  std::string name;
  std::string grid_file;
  std::vector<SweepItem> items;
};

// Expands and resolves every item (unknown env, bad settings: one located error, nothing written).
SweepManifest plan_sweep(const GridSpec& grid);
// Writes DIR/manifest.json atomically (creating DIR). Re-planning an edited grid into the same DIR
// is fine: runs are kept by id, so unchanged items keep their results.
void write_manifest(const SweepManifest& m, const std::string& dir);
SweepManifest read_manifest(const std::string& dir);

// The id `it` resolves to with this build (equal to it.id unless defaults or the config file changed).
std::string recompute_item_id(const SweepItem& it);

nlohmann::json item_to_json(const SweepItem& it);
std::string item_run_dir(const std::string& sweep_dir, const SweepItem& it);   // DIR/runs/<id>

}  // namespace usc
