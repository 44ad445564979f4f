#pragma once
// A sweep's grid file (docs/experiments.md): envs × agents (and named variants) × seeds, with
// settings applied to every run. Parsed with the scenario loader's located reader, so every error
// is one line "grid.yaml:line:column: field: problem" and is raised before anything is written.
#include <string>
#include <utility>
#include <vector>

namespace usc {

// A named agent variant: a base agent plus settings of its own; it becomes a row of its own.
struct GridVariant {
  std::string name;
  std::string agent;
  std::vector<std::string> sets;  // "key=value", as `usc train --set`
  std::vector<int> set_lines;     // line of each setting in the grid file (for messages)
};

struct GridSpec {
  std::string file;                       // where it was read from (for messages)
  std::string name;
  std::vector<std::string> envs;          // ids or scenario files (resolved against the grid's folder)
  std::vector<std::string> agents;        // ddpg | sc | csc | usc-nr | usc
  std::vector<GridVariant> variants;
  std::vector<long long> seeds;
  long long steps = 0;                    // 0 = the config's train.steps
  std::string config_file;                // optional YAML config (resolved against the grid's folder)
  std::vector<std::string> sets;          // applied to every run
  std::vector<int> set_lines;
  int eval_episodes = 10;
  int costmap_layouts = 0;                // 0 = no cost maps
  int costmap_grid = 128;
};

// Reads and checks a grid file: unknown keys, types, ranges, unknown agents, duplicate seeds,
// envs and variant names. Settings keys are checked by the planner (it resolves every run).
GridSpec load_grid(const std::string& path);
GridSpec parse_grid(const std::string& text, const std::string& file);

}  // namespace usc
