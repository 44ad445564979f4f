// `usc sweep collect DIR`: DIR/results.csv, one row per finished item.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_plan.h"

namespace {
struct CollectOpts {
  std::string dir;
  std::vector<std::string> keep;
  bool json = false;
};

usc::cli::Registrar reg(73, [](CLI::App& app) {
  auto o = std::make_shared<CollectOpts>();
  auto* c = usc::cli::sweep_command(app)->add_subcommand("collect", "Write DIR/results.csv from the finished items");
  c->add_option("dir", o->dir, "Sweep folder")->required();
  c->add_option("--keep", o->keep,
                 "Earlier results.csv files whose rows stand in for items without a result here (matched by id; "
                 "e.g. the committed rows of a sweep folder lost with its machine)")
      ->check(CLI::ExistingFile);
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    const usc::SweepManifest m = usc::read_manifest(o->dir);
    const usc::CollectReport r = usc::collect_sweep(o->dir, m, o->keep);
    std::printf("%d rows -> %s", r.rows, r.csv.c_str());
    if (r.kept) std::printf(" (%d kept from --keep)", r.kept);
    if (r.foreign) std::printf(" (%d --keep rows of other sweeps left out)", r.foreign);
    if (r.missing) std::printf(" (%d items have no result yet: usc sweep status %s)", r.missing, o->dir.c_str());
    std::printf("\n");
    if (o->json) std::printf("%s\n", nlohmann::json({{"rows", r.rows}, {"csv", r.csv}, {"missing", r.missing}, {"kept", r.kept}, {"foreign", r.foreign}}).dump().c_str());
  });
});
}  // namespace
