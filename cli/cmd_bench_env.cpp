// `usc bench env`: env steps per second with uniform random actions, one thread.
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "common/rng.h"
#include "cli/command.h"
#include "testbed/registry.h"

namespace {
struct Opts { std::string env = "CarGoal2"; int steps = 200000; uint64_t seed = 0; bool json = false; };

usc::cli::Registrar reg(90, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();  // owned by the callback: no leak at exit (LeakSanitizer)
  auto* c = usc::cli::bench_command(app)->add_subcommand("env", "Env steps per second (random actions, one core)");
  c->add_option("--env", o->env, "Env id or scenario file")->capture_default_str();
  c->add_option("--steps", o->steps, "Env steps to time")->capture_default_str()->check(CLI::Range(1, 1000000000));
  c->add_option("--seed", o->seed, "Seed")->capture_default_str()->check(usc::cli::seed_check());
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    auto env = usc::make_env(o->env);
    const int m = env->spec().action_space.size();
    usc::Rng rng(o->seed, 1);
    Eigen::VectorXd a(m);
    env->reset(o->seed);
    // Warm-up: one short episode so that lazily sized buffers are in place.
    for (int i = 0; i < 200; ++i) {
      for (int j = 0; j < m; ++j) a[j] = rng.uniform(-1.0, 1.0);
      const auto& r = env->step(a);
      if (r.terminated || r.truncated) env->reset();
    }
    int resets = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < o->steps; ++i) {
      for (int j = 0; j < m; ++j) a[j] = rng.uniform(-1.0, 1.0);
      const auto& r = env->step(a);
      if (r.terminated || r.truncated) { env->reset(); ++resets; }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double sps = o->steps / s;
    std::printf("%s: %d env steps in %.3f s = %.0f env steps/s (%d resets included)\n", o->env.c_str(), o->steps,
                s, sps, resets);
    if (o->json)
      std::printf("%s\n", nlohmann::json{{"env", o->env}, {"steps", o->steps}, {"seconds", s},
                                         {"env_steps_per_s", sps}}.dump().c_str());
  });
});
}  // namespace
