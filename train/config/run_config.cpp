#include "train/config/run_config.h"

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"

namespace usc {
namespace {

// Agent fields the trainer sets itself; naming one in a config is a clear error, not "unknown".
bool is_reserved(const std::string& key) {
  return key == "agent.algo" || key == "agent.obs_dim" || key == "agent.act_dim";
}

}  // namespace

ConfigSchema make_schema(RunConfig& rc) {
  ConfigSchema s;
  TrainConfig& t = rc.train;
  s.add(setting("train.steps", &t.steps, 1, 1e12, "total env steps"));
  s.add(setting("train.seed", &t.seed, 0, 9007199254740992.0, "master seed"));
  s.add(setting("train.max_episode_steps", &t.max_episode_steps, 0, 1e7, "episode step limit (0 = env's)"));
  s.add(setting("train.eval_every", &t.eval_every, 0, 1e12, "env steps between test rounds (0 = end only)"));
  s.add(setting("train.eval_episodes", &t.eval_episodes, 0, 100000, "test episodes per round"));
  s.add(setting("train.log_every", &t.log_every, 1, 1e12, "env steps between log rows"));
  s.add(setting("train.checkpoint_every", &t.checkpoint_every, 0, 1e12,
                "env steps between checkpoints (0 = end only)"));
  s.add(setting("train.keep_checkpoints", &t.keep_checkpoints, 1, 1000, "newest checkpoints kept"));
  s.add(setting("train.checkpoint_replay", &t.checkpoint_replay, "store the replay buffer"));
  s.add(setting("train.progress", &t.progress, {"auto", "bar", "lines", "none"}, "terminal progress display"));
  for (Setting f : describe(rc.agent)) {
    f.key = "agent." + f.key;
    if (is_reserved(f.key)) s.reserve(f.key, "set by --agent and the env, not by a config");
    else s.add(std::move(f));
  }
  return s;
}

RunConfig resolve_config(const ConfigRequest& req) {
  RunConfig rc;
  rc.env_id = req.env_id;
  rc.agent_name = req.agent_name;
  rc.agent.algo = req.algo ? *req.algo : parse_algo(req.agent_name);  // UscError listing the valid names
  ConfigSchema schema = make_schema(rc);
  ConfigErrors errors;
  std::set<std::string> set_keys;

  if (req.use_embedded_default) {
    apply_yaml_config(schema, embedded_default_config(), "<embedded default config>", req.env_id,
                      req.valid_env_ids, errors, &set_keys);
    rc.sources.push_back("<embedded default config>");
  }
  if (!req.config_file.empty()) {
    const std::string text = read_file(req.config_file);  // UscError naming the path
    apply_yaml_config(schema, text, req.config_file, req.env_id, req.valid_env_ids, errors, &set_keys);
    rc.sources.push_back(req.config_file);
  }
  for (const auto& a : req.sets) {
    apply_set(schema, a, errors, &set_keys);
    rc.sources.push_back("--set " + a);
  }
  errors.throw_if_any();
  if (req.steps) {
    if (*req.steps < 1) throw InputError("steps", "steps: must be >= 1, got " + std::to_string(*req.steps));
    rc.train.steps = *req.steps;
    rc.sources.push_back("--steps " + std::to_string(*req.steps));
  }
  if (req.seed) {
    if (*req.seed < 0) throw InputError("seed", "seed: must be >= 0, got " + std::to_string(*req.seed));
    rc.train.seed = *req.seed;
    rc.sources.push_back("--seed " + std::to_string(*req.seed));
  }

  // chi: an explicit agent.cost_limit wins, else the env's own (its scenario file or MuJoCo task).
  if (set_keys.count("agent.cost_limit")) {
    rc.cost_limit_source = "config";
  } else {
    rc.agent.cost_limit = req.env_cost_limit;
    rc.cost_limit_source = "env";
  }

  // Cross-field checks: the agent's own, then the loop's.
  try {
    AgentConfig probe = rc.agent;
    probe.obs_dim = 1;
    probe.act_dim = 1;
    validate(probe);
  } catch (const UscError& e) {
    throw UscError("config: agent." + std::string(e.what()));
  }
  if (rc.agent.lambda_signal == "test" && (rc.train.eval_every < 1 || rc.train.eval_episodes < 1))
    throw UscError("config: agent.lambda.signal: 'test' reads the test rounds during training, which need "
                   "train.eval_every > 0 and train.eval_episodes > 0 (got " + std::to_string(rc.train.eval_every) +
                   " and " + std::to_string(rc.train.eval_episodes) + ")");
  return rc;
}

nlohmann::json run_config_to_json(RunConfig rc) {
  ConfigSchema schema = make_schema(rc);
  nlohmann::json j;
  j["env"] = rc.env_id;
  j["agent"] = rc.agent_name;
  j["obs_dim"] = rc.agent.obs_dim;
  j["act_dim"] = rc.agent.act_dim;
  j["sources"] = rc.sources;
  j["cost_limit_source"] = rc.cost_limit_source;
  j["config"] = config_to_json(schema);
  return j;
}

RunConfig run_config_from_json(const nlohmann::json& j, const std::string& file) {
  RunConfig rc;
  try {
    rc.env_id = j.at("env").get<std::string>();
    rc.agent_name = j.at("agent").get<std::string>();
    rc.agent.algo = parse_algo(rc.agent_name);
    rc.agent.obs_dim = j.at("obs_dim").get<int>();
    rc.agent.act_dim = j.at("act_dim").get<int>();
    rc.sources = j.at("sources").get<std::vector<std::string>>();
    rc.cost_limit_source = j.at("cost_limit_source").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw UscError(file + ": not a usc config.json: " + e.what());
  }
  ConfigSchema schema = make_schema(rc);
  ConfigErrors errors;
  if (!j.contains("config")) throw UscError(file + ": config: missing");
  apply_json_config(schema, j.at("config"), file, errors);
  errors.throw_if_any();
  return rc;
}

RunConfig load_run_config(const std::string& run_dir) {
  const std::string file = run_dir + "/config.json";
  if (!std::filesystem::exists(file)) throw UscError(file + ": not found (is " + run_dir + " a usc run folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw UscError(file + ": not valid JSON: " + e.what());
  }
  return run_config_from_json(j, file);
}

}  // namespace usc
