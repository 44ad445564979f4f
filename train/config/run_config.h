#pragma once
// The fully resolved configuration of one training run: the train-side keys (train.*), every agent
// hyper-parameter (agent.*, from agents/agent_config.h's describe()), the env id and the agent name.
// Library usc_config (train/config/): it needs the agents' keys but no env, so the config fuzz target
// links it without the rest of usc_train.
// Resolution order, later wins: built-in struct defaults < embedded default config < --config FILE
// (its `defaults:` block, then its section for the env) < --set key=value < --steps/--seed flags.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "train/config/config_schema.h"

namespace usc {

struct TrainConfig {
  int64_t steps = 100000;           // total env steps of the run
  int64_t seed = 0;                 // master seed: agent, env episodes and test episodes derive from it
  int max_episode_steps = 0;        // 0 = the env's own limit; smaller values truncate earlier (CI)
  int64_t eval_every = 10000;       // env steps between test rounds (0 = only at the end)
  int eval_episodes = 5;            // deterministic test episodes per round (0 = none)
  int64_t log_every = 1000;         // env steps between progress.csv / metrics.jsonl rows
  int64_t checkpoint_every = 10000; // env steps between checkpoints (0 = only at the end)
  int keep_checkpoints = 2;         // newest checkpoints kept (>= 1: the last good one always stays)
  bool checkpoint_replay = true;    // store the replay buffer (needed for an exact resume)
  std::string progress = "auto";    // auto (bar on a tty, lines otherwise) | bar | lines | none
};

struct RunConfig {
  std::string env_id;
  std::string agent_name;           // ddpg | sc | csc | usc-nr | usc
  TrainConfig train;
  AgentConfig agent;
  std::vector<std::string> sources; // what was applied, in order (for config.json)
  std::string cost_limit_source;    // "config" | "env" (run folders of older builds: also "table", "fallback")
};

// Every settable key of `rc` (pointers into rc: rebuild after copying rc).
ConfigSchema make_schema(RunConfig& rc);

// The config compiled into the binary (identical to configs/default.yaml).
const std::string& embedded_default_config();

struct ConfigRequest {
  std::string env_id;
  std::string agent_name;
  std::optional<Algo> algo;                // agent_name already parsed by the caller; empty = parse it here
  std::string config_file;                 // "" = none
  std::vector<std::string> sets;           // "key=value"
  std::optional<int64_t> steps, seed;      // --steps / --seed
  std::vector<std::string> valid_env_ids;  // section names allowed in config files
  double env_cost_limit = 0.0;             // EnvSpec::cost_limit, chi unless a config sets agent.cost_limit
  bool use_embedded_default = true;
};

// Reads and validates everything; throws UscError "file:line:column: key: problem (valid: ...)"
// before any work starts. obs_dim/act_dim are left for the caller (they come from the env).
RunConfig resolve_config(const ConfigRequest& req);

// config.json: {"env", "agent", "sources", "cost_limit_source", "config": {"train": {..}, "agent": {..}}}
nlohmann::json run_config_to_json(RunConfig rc);
RunConfig run_config_from_json(const nlohmann::json& j, const std::string& file);
// Reads RUN/config.json (UscError naming the file when missing or damaged).
RunConfig load_run_config(const std::string& run_dir);

}  // namespace usc
