#include "train/run_setup.h"

#include <filesystem>
#include <iostream>
#include <utility>

#include "agents/agent_config.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "train/eval_files.h"
#include "testbed/registry.h"
#include "train/checkpoint_store.h"
#include "train/trainer.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

// The entries a run folder consists of (what --force may remove).
const char* kRunEntries[] = {"config.json", "progress.csv", "metrics.jsonl", "final.json", "agent.bin", "checkpoints",
                             "eval.csv", "eval.json"};

std::unique_ptr<Agent> build_agent(const RunConfig& rc) {
  return make_agent(rc.agent, static_cast<uint64_t>(rc.train.seed));
}

void write_config_json(const std::string& dir, const RunConfig& rc) {
  write_file_atomic(dir + "/config.json", run_config_to_json(rc).dump(2) + "\n");
}

}  // namespace

void prepare_new_run_dir(const std::string& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw UscError(dir + ": exists and is not a folder");
    if (!fs::is_empty(dir, ec)) {
      if (!force)
        throw UscError(dir + ": run folder exists and is not empty; use --force to overwrite it or "
                       "`usc resume --run " + dir + "` to continue it");
      for (const char* e : kRunEntries) fs::remove_all(fs::path(dir) / e, ec);
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw UscError(dir + ": cannot create the run folder: " + ec.message());
}


namespace {

// A bad --agent first: cheapest to report (parsed once; resolve_config takes the result). Safety-Gymnasium's
// ids run as ours, so a config's CarGoal1: section applies to SafetyCarGoal1-v0 too.
void check_agent_and_canonicalize(ConfigRequest& req) {
  req.algo = parse_algo(req.agent_name);
  req.env_id = canonical_env_id(req.env_id);
}

RunConfig resolve_with_spec(ConfigRequest req, const EnvSpec& spec) {
  req.valid_env_ids = registered_env_ids();   // the config's valid sections; no env built
  req.env_cost_limit = spec.cost_limit;
  RunConfig rc = resolve_config(req);
  rc.agent.obs_dim = spec.observation_space.size();
  rc.agent.act_dim = spec.action_space.size();
  return rc;
}

}  // namespace

RunConfig resolve_new_run(ConfigRequest req) {
  check_agent_and_canonicalize(req);
  const EnvSpec spec = env_spec(req.env_id);   // no env built; an unknown id lists the valid ones
  return resolve_with_spec(std::move(req), spec);
}

nlohmann::json train_new_run(const ConfigRequest& req, const std::string& out_dir, bool force,
                             const std::function<void(const RunConfig&)>& announce) {
  ConfigRequest checked = req;
  check_agent_and_canonicalize(checked);   // before the level is read, as resolve_new_run orders them
  auto envs = make_envs(checked.env_id, 2);  // training and evaluation envs from one read of the level
  RunConfig rc = resolve_with_spec(checked, envs[0]->spec());
  prepare_new_run_dir(out_dir, force);
  write_config_json(out_dir, rc);
  if (announce) announce(rc);
  if (const std::string notice = lambda_cap_notice(rc.agent); !notice.empty())
    std::cerr << "usc: note: " << notice << "\n";
  TrainerOptions o;
  o.run_dir = out_dir;
  o.config = rc;
  Trainer t(o, std::move(envs[0]), std::move(envs[1]), build_agent(rc));
  return t.run();
}

nlohmann::json resume_run(const std::string& run_dir, std::optional<int64_t> steps) {
  RunConfig rc = load_run_config(run_dir);
  if (steps) {
    if (*steps < 1) throw InputError("steps", "steps: must be >= 1, got " + std::to_string(*steps));
    rc.train.steps = *steps;
  }
  TrainerOptions o;
  o.run_dir = run_dir;
  o.config = rc;
  auto envs = make_envs(rc.env_id, 2);  // training and evaluation envs from one read of the level
  Trainer t(o, std::move(envs[0]), std::move(envs[1]), build_agent(rc));
  const int64_t at = t.restore();
  // at == total without final.json: killed while finishing; run() only finishes it.
  if (at > rc.train.steps || (at == rc.train.steps && fs::exists(run_dir + "/final.json")))
    throw UscError(run_dir + ": the run is already at env step " + std::to_string(at) +
                   (steps ? " (>= --steps " + std::to_string(*steps) + ")"
                          : " (its configured total); pass --steps N with a larger N to continue"));
  if (steps) {
    rc.sources.push_back("resume --steps " + std::to_string(*steps));
    write_config_json(run_dir, rc);
  }
  std::error_code ec;
  fs::remove(run_dir + "/final.json", ec);  // no stale summary while the run goes on
  return t.run();
}

std::unique_ptr<Agent> load_run_agent(const std::string& run_dir, const RunConfig& rc, std::string* source) {
  auto agent = build_agent(rc);
  std::string file = run_dir + "/agent.bin";
  if (!fs::exists(file)) {
    CheckpointStore store(run_dir);
    auto c = store.latest_good([](const std::string& m) { std::cerr << "usc: warning: " << m << "\n"; });
    if (!c) throw UscError(run_dir + ": no trained agent (no agent.bin and no usable checkpoint)");
    file = c->dir + "/agent.bin";
  }
  agent->load(file);
  if (source) *source = file;
  return agent;
}

EvalReport evaluate_run(const std::string& run_dir, int episodes, std::optional<int64_t> seed) {
  if (episodes < 1) throw InputError("episodes", "episodes: must be >= 1, got " + std::to_string(episodes));
  RunConfig rc = load_run_config(run_dir);
  EvalReport rep;
  auto agent = load_run_agent(run_dir, rc, &rep.agent_file);
  auto env = make_env(rc.env_id);
  rep.seed = static_cast<uint64_t>(seed ? *seed : rc.train.seed);
  Evaluator ev(rc.agent.obs_dim, rc.agent.act_dim, episodes);
  rep.summary = ev.run(*env, *agent, rep.seed, kEvalCommand, episodes, rc.train.max_episode_steps);
  rep.cost_limit = rc.agent.cost_limit;
  rep.tail = cost_tail(ev.episodes(), episodes, rep.cost_limit);
  write_eval_files(run_dir, ev, rep.summary, rep.tail, rep.cost_limit, rep.seed, rep.agent_file);
  return rep;
}

}  // namespace usc
