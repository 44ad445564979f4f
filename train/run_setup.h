#pragma once
// What the `usc train / resume / eval` commands do, as library functions (the CLI files only parse
// flags). Everything that can be rejected (flags, config, env id, run folder) is checked before the
// run folder is touched.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "agents/agent.h"
#include "testbed/core/env.h"
#include "train/config/run_config.h"
#include "train/evaluate.h"

namespace usc {

// Throws unless `dir` is absent or empty; with force, the run-folder entries we own are removed.
void prepare_new_run_dir(const std::string& dir, bool force);

// Resolves the config for a new run: the env's spec first (its id checked, no env built; the spec gives the
// observation and action sizes and the cost limit chi), then every config source.
RunConfig resolve_new_run(ConfigRequest req);

// `usc train`: resolve, refuse an existing folder, write config.json, train. Returns final.json.
// `announce` (optional) is called once everything is validated, before training starts.
nlohmann::json train_new_run(const ConfigRequest& req, const std::string& out_dir, bool force,
                             const std::function<void(const RunConfig&)>& announce = nullptr);

// `usc resume`: continue from the newest good checkpoint to `steps` total env steps (default: the
// config's). Returns final.json.
nlohmann::json resume_run(const std::string& run_dir, std::optional<int64_t> steps);

// The trained agent of a run: RUN/agent.bin when the run completed, else the newest good checkpoint.
// `source` receives the file loaded.
std::unique_ptr<Agent> load_run_agent(const std::string& run_dir, const RunConfig& rc, std::string* source = nullptr);

struct EvalReport {
  EvalSummary summary;
  CostTail tail;            // median episode cost, share of episodes above cost_limit
  double cost_limit = 0.0;  // the run's chi
  std::string agent_file;
  uint64_t seed = 0;
};
// `usc eval`: `episodes` deterministic episodes on fresh seeds (stream kEvalCommand).
EvalReport evaluate_run(const std::string& run_dir, int episodes, std::optional<int64_t> seed);

}  // namespace usc
