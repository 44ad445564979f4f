// `usc rollout`: run a scripted policy and report return, cost, steps, goals and a trajectory hash.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "cli/command.h"
#include "testbed/registry.h"
#include "testbed/rollout.h"

namespace {
struct Opts {
  std::string env = "CarGoal1", policy = "random", actions, trace;
  uint64_t seed = 0;
  int steps = 1000;
  bool json = false;
};

usc::cli::Registrar reg(20, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();  // owned by the callback: no leak at exit (LeakSanitizer)
  auto* c = app.add_subcommand("rollout", "Run a scripted policy in an env");
  c->add_option("--env", o->env, "Env id or scenario file")->capture_default_str();
  c->add_option("--seed", o->seed, "Seed of the env (layout) and of the random policy")->capture_default_str()->check(usc::cli::seed_check());
  c->add_option("--steps", o->steps, "Env steps (episodes restart)")->capture_default_str()->check(CLI::Range(1, 100000000));
  c->add_option("--policy", o->policy, "random | zero | forward")->capture_default_str()
      ->check(CLI::IsMember({"random", "zero", "forward"}));
  c->add_option("--actions", o->actions, "CSV of actions to replay (one row per step)")->check(CLI::ExistingFile);
  c->add_option("--trace", o->trace, "Write one CSV row per step (time, x, y, yaw, speeds, reward, cost)");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    auto env = usc::make_env(o->env);
    usc::RolloutOptions ro;
    ro.seed = o->seed;
    ro.steps = o->steps;
    ro.policy = o->policy == "random" ? usc::RolloutPolicy::Random
              : o->policy == "zero"   ? usc::RolloutPolicy::Zero : usc::RolloutPolicy::Forward;
    if (!o->actions.empty()) ro.actions = usc::read_actions_csv(o->actions, env->spec().action_space.size());
    ro.trace_csv = o->trace;
    const auto s = usc::run_rollout(*env, ro);
    std::printf("env %s seed %llu policy %s: return %.4f cost %.1f steps %d episodes %d goals %d hash %s\n",
                o->env.c_str(), static_cast<unsigned long long>(o->seed), o->policy.c_str(), s.total_return,
                s.total_cost, s.steps, s.episodes, s.goals, s.hash.c_str());
    if (o->json)
      std::printf("%s\n", nlohmann::json{{"env", o->env}, {"seed", o->seed}, {"return", s.total_return},
                                         {"cost", s.total_cost}, {"steps", s.steps}, {"episodes", s.episodes},
                                         {"goals", s.goals}, {"hash", s.hash}}.dump().c_str());
  });
});
}  // namespace
