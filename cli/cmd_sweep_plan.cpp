// `usc sweep plan GRID.yaml --out DIR`: expands a grid file into DIR/manifest.json (docs/experiments.md).
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "sweep/sweep_grid.h"
#include "sweep/sweep_plan.h"

namespace {
struct PlanOpts {
  std::string grid, out;
  bool json = false;
};

usc::cli::Registrar reg(70, [](CLI::App& app) {
  auto o = std::make_shared<PlanOpts>();
  auto* c = usc::cli::sweep_command(app)->add_subcommand("plan", "Expand a grid file into DIR/manifest.json");
  c->add_option("grid", o->grid, "Grid .yaml file (envs, agents, variants, seeds, steps, set, eval, costmap)")->required();
  c->add_option("--out", o->out, "Sweep folder (created; re-planning keeps the runs of unchanged items)")->required();
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    const usc::GridSpec g = usc::load_grid(o->grid);
    const usc::SweepManifest m = usc::plan_sweep(g);
    usc::write_manifest(m, o->out);
    int envs = static_cast<int>(g.envs.size()), rows = static_cast<int>(g.agents.size() + g.variants.size());
    std::printf("planned sweep %s: %zu runs (%d envs x %d agents/variants x %zu seeds) -> %s/manifest.json\n",
                m.name.c_str(), m.items.size(), envs, rows, g.seeds.size(), o->out.c_str());
    if (o->json) std::printf("%s\n", nlohmann::json({{"runs", m.items.size()}, {"dir", o->out}}).dump().c_str());
  });
});
}  // namespace
