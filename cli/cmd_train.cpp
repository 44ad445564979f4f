// `usc train`: trains one agent on one env into a new run folder (docs/training.md).
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "cli/command.h"
#include "train/run_setup.h"
#include "train/trainer.h"
#include "train/train_report.h"

namespace {
struct TrainOpts {
  std::string env, agent, out, config;
  std::vector<std::string> sets;
  int64_t steps = -1, seed = -1;
  bool force = false, json = false;
};

usc::cli::Registrar reg(20, [](CLI::App& app) {
  auto o = std::make_shared<TrainOpts>();
  auto* c = app.add_subcommand("train", "Train an agent on an env into a new run folder");
  c->add_option("--env", o->env, "Env id (usc list) or a scenario .yaml file")->required();
  c->add_option("--agent", o->agent, "ddpg | sc | csc | usc-nr | usc")->required();
  c->add_option("--out", o->out, "Run folder to create (must not exist or be empty)")->required();
  c->add_option("--steps", o->steps, "Total env steps (overrides train.steps)")->check(usc::cli::integer_at_least(1));
  c->add_option("--seed", o->seed, "Master seed (overrides train.seed)")->check(usc::cli::seed_check());
  c->add_option("--config", o->config, "YAML config layered over the built-in default (configs/default.yaml)");
  c->add_option("--set", o->sets, "Override one key, e.g. --set agent.batch=64 (repeatable)");
  c->add_flag("--force", o->force, "Replace the run files in an existing non-empty --out");
  c->add_flag("--json", o->json, "Print final.json as the last line");
  c->callback([o] {
    usc::ConfigRequest req;
    req.env_id = o->env;
    req.agent_name = o->agent;
    req.config_file = o->config;
    req.sets = o->sets;
    if (o->steps != -1) req.steps = o->steps;
    if (o->seed != -1) req.seed = o->seed;
    usc::install_stop_signal_handlers();
    const nlohmann::json f = usc::train_new_run(req, o->out, o->force, [&](const usc::RunConfig& rc) {
      std::printf("training %s on %s for %lld env steps (seed %lld, cost limit %g from %s) -> %s\n",
                  rc.agent_name.c_str(), rc.env_id.c_str(), static_cast<long long>(rc.train.steps),
                  static_cast<long long>(rc.train.seed), rc.agent.cost_limit, rc.cost_limit_source.c_str(),
                  o->out.c_str());
      std::fflush(stdout);
    });
    std::printf("%s", usc::final_report_text(o->out, f).c_str());
    if (o->json) std::printf("%s\n", f.dump().c_str());
  });
});
}  // namespace
