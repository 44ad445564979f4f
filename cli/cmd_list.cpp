// `usc list`: every env id with its observation and action sizes, episode length and cost limit.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "testbed/registry.h"

namespace {
usc::cli::Registrar reg(10, [](CLI::App& app) {
  auto* c = app.add_subcommand("list", "List env ids with observation and action sizes");
  auto json = std::make_shared<bool>(false);  // owned by the callback: no leak at exit (LeakSanitizer)
  c->add_flag("--json", *json, "Print one JSON object as the last line");
  c->callback([json] {
    const auto envs = usc::list_envs();
    nlohmann::json j = nlohmann::json::array();
    std::printf("%-28s %-7s %5s %5s %6s %10s\n", "id", "family", "obs", "act", "steps", "cost_limit");
    for (const auto& e : envs) {
      std::printf("%-28s %-7s %5d %5d %6d %10.2f\n", e.id.c_str(), e.family.c_str(), e.obs_dim, e.act_dim,
                  e.max_episode_steps, e.cost_limit);
      j.push_back({{"id", e.id}, {"family", e.family}, {"obs_dim", e.obs_dim}, {"act_dim", e.act_dim},
                   {"max_episode_steps", e.max_episode_steps}, {"cost_limit", e.cost_limit}});
    }
    nlohmann::json aliases = nlohmann::json::object();
    for (const auto& a : usc::env_aliases()) {
      std::printf("%-28s alias of %s\n", a.alias.c_str(), a.id.c_str());
      aliases[a.alias] = a.id;
    }
    std::printf("Any scenario file path (e.g. scenarios/examples/maze_of_boxes.yaml) is also an env id.\n");
    if (*json) std::printf("%s\n", nlohmann::json{{"envs", j}, {"aliases", aliases}}.dump().c_str());
  });
});
}  // namespace
