// `usc sweep costmaps DIR`: Table 2's cost maps for the finished car items of a sweep planned without them.
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/error.h"
#include "sweep/sweep_item.h"
#include "sweep/sweep_plan.h"

namespace {
struct CostmapsOpts {
  std::string dir;
  int layouts = 5, grid = 128, index = -1;
  bool json = false;
};

usc::cli::Registrar reg(76, [](CLI::App& app) {
  auto o = std::make_shared<CostmapsOpts>();
  auto* c = usc::cli::sweep_command(app)->add_subcommand(
      "costmaps", "Add cost maps to finished car items planned without them (then usc sweep collect)");
  c->add_option("dir", o->dir, "Sweep folder")->required();
  c->add_option("--layouts", o->layouts, "Layouts per item (default 5)")->check(CLI::Range(1, 1000));
  c->add_option("--grid", o->grid, "Cells per side (default 128)")->check(CLI::Range(8, 4096));
  c->add_option("--index", o->index, "Only this item");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    const usc::SweepManifest m = usc::read_manifest(o->dir);
    if (o->index >= static_cast<int>(m.items.size()))
      throw usc::UscError("--index " + std::to_string(o->index) + ": the sweep has " + std::to_string(m.items.size()) +
                          " items");
    int added = 0, skipped = 0;
    for (const auto& it : m.items) {
      if (o->index >= 0 && it.index != o->index) continue;
      if (const auto maps = usc::add_item_costmaps(o->dir, it, o->layouts, o->grid)) {
        const auto& mean = maps->at("mean");
        std::printf("item %d (%s, seed %lld): %d layouts, Gradient MSE %.3f, Contrast Error %.3f, Entropy Error %.3f\n",
                    it.index, it.label.c_str(), static_cast<long long>(it.seed), o->layouts,
                    mean.at("gradient_mse").get<double>(), mean.at("contrast_error").get<double>(),
                    mean.at("entropy_error").get<double>());
        std::fflush(stdout);
        ++added;
      } else {
        ++skipped;
      }
    }
    std::printf("%d items got cost maps, %d left as they were (unfinished, running, with maps, or not a car level)\n",
                added, skipped);
    if (o->json) std::printf("%s\n", nlohmann::json({{"added", added}, {"skipped", skipped}}).dump().c_str());
  });
});
}  // namespace
