// `usc eval`: the deterministic policy of a run on fresh episodes; mean +- std of return and cost.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "train/config/run_config.h"
#include "train/run_setup.h"

namespace {
struct EvalOpts {
  std::string run;
  int episodes = 10;
  int64_t seed = -1;
  bool json = false;
};

usc::cli::Registrar reg(24, [](CLI::App& app) {
  auto o = std::make_shared<EvalOpts>();
  auto* c = app.add_subcommand("eval", "Evaluate a run's deterministic policy");
  c->add_option("--run", o->run, "Run folder")->required();
  c->add_option("--episodes", o->episodes, "Episodes (default 10)")->check(usc::cli::integer_at_least(1));
  c->add_option("--seed", o->seed, "Seed of the episode stream (default: the run's seed)")->check(usc::cli::seed_check());
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    std::optional<int64_t> seed;
    if (o->seed != -1) seed = o->seed;
    const usc::RunConfig rc = usc::load_run_config(o->run);
    const usc::EvalReport r = usc::evaluate_run(o->run, o->episodes, seed);
    const auto& s = r.summary;
    std::printf("%s / %s (%s): return %.3f +- %.3f, cost %.3f +- %.3f (limit %.3g; median %.3g, %.0f%% of episodes "
                "above), length %.1f over %d episodes\n",
                rc.env_id.c_str(), rc.agent_name.c_str(), r.agent_file.c_str(), s.return_mean, s.return_std,
                s.cost_mean, s.cost_std, rc.agent.cost_limit, r.tail.median, 100.0 * r.tail.above_limit,
                s.length_mean, s.episodes);
    if (o->json) {
      const nlohmann::json j = {{"run", o->run},           {"env", rc.env_id},
                                {"agent", rc.agent_name},  {"episodes", s.episodes},
                                {"return_mean", s.return_mean}, {"return_std", s.return_std},
                                {"cost_mean", s.cost_mean},     {"cost_std", s.cost_std},
                                {"cost_median", r.tail.median}, {"cost_above_limit", r.tail.above_limit},
                                {"length_mean", s.length_mean}, {"cost_limit", rc.agent.cost_limit},
                                {"seed", r.seed},          {"agent_file", r.agent_file}};
      std::printf("%s\n", j.dump().c_str());
    }
  });
});
}  // namespace
