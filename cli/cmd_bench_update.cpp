// `usc bench update`: agent updates per second on random transitions (one core).
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/agent_config.h"
#include "agents/update_bench.h"
#include "common/error.h"
#include "cli/command.h"

namespace {

struct Options {
  std::string agent = "sc";
  std::string hidden = "64,64";
  int batch = 256, obs = 72, act = 2;
  double seconds = 2.0;
  std::vector<std::string> sets;
  bool json = false;
};

void run(const Options& o) {
  usc::AgentConfig cfg;
  auto set = [&](const std::string& key, const std::string& value, const std::string& flag) {
    try {
      usc::set_field(cfg, key, value);
    } catch (const usc::UscError& e) {
      throw usc::UscError(flag + ": " + e.what());
    }
  };
  set("algo", o.agent, "--agent");
  set("actor_hidden", o.hidden, "--hidden");
  set("critic_hidden", o.hidden, "--hidden");
  set("batch", std::to_string(o.batch), "--batch");
  set("obs_dim", std::to_string(o.obs), "--obs");
  set("act_dim", std::to_string(o.act), "--act");
  for (const auto& kv : o.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw usc::UscError("--set: '" + kv + "' is not key=value");
    set(kv.substr(0, eq), kv.substr(eq + 1), "--set");
  }
  usc::validate(cfg);
  const usc::UpdateBenchResult r = usc::bench_updates(cfg, o.seconds);
  std::printf(
      "agent %s hidden %s batch %d obs %d act %d: %.1f updates/s, %.3f ms/update wall, %.3f ms/update CPU "
      "(%lld updates in %.2f s)\n",
      usc::to_string(cfg.algo), o.hidden.c_str(), cfg.batch, cfg.obs_dim, cfg.act_dim, r.updates_per_s, r.ms_per_update,
      r.cpu_ms_per_update, static_cast<long long>(r.updates), r.seconds);
  if (o.json) {
    nlohmann::json j = {{"agent", usc::to_string(cfg.algo)}, {"hidden", cfg.critic_hidden}, {"batch", cfg.batch},
                        {"obs", cfg.obs_dim},   {"act", cfg.act_dim},   {"updates", r.updates},
                        {"seconds", r.seconds}, {"updates_per_s", r.updates_per_s},
                        {"ms_per_update", r.ms_per_update}, {"cpu_ms_per_update", r.cpu_ms_per_update}};
    std::printf("%s\n", j.dump().c_str());
  }
}

usc::cli::Registrar reg(60, [](CLI::App& app) {
  auto opts = std::make_shared<Options>();
  auto* c = usc::cli::bench_command(app)->add_subcommand("update", "Agent updates per second (one core)");
  c->add_option("--agent", opts->agent, "ddpg | sc | csc | usc-nr | usc")->capture_default_str();
  c->add_option("--hidden", opts->hidden, "hidden layer sizes of actor and critics, e.g. 256,256")
      ->capture_default_str();
  c->add_option("--batch", opts->batch, "minibatch size")->capture_default_str();
  c->add_option("--obs", opts->obs, "observation size")->capture_default_str();
  c->add_option("--act", opts->act, "action size")->capture_default_str();
  c->add_option("--seconds", opts->seconds, "minimum measuring time")->capture_default_str()->check(CLI::Range(1e-3, 3600.0));
  c->add_option("--set", opts->sets, "any agent setting key=value (repeatable)");
  c->add_flag("--json", opts->json, "last line: one JSON object");
  c->callback([opts] { run(*opts); });
});

}  // namespace
