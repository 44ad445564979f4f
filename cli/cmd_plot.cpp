// `usc plot`: learning curves of one or more runs (return and cost vs env steps, mean +- std over seeds).
#include <cstdio>
#include <memory>

#include <filesystem>

#include "cli/command.h"
#include "common/error.h"
#include "report/plot_curves.h"
#include "report/plot_tradeoff.h"
#include "report/results_table.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_plan.h"

namespace {
usc::cli::Registrar reg(26, [](CLI::App& app) {
  auto o = std::make_shared<usc::PlotOptions>();
  auto tradeoff = std::make_shared<std::string>();
  auto* c = app.add_subcommand("plot", "Plot learning curves of runs, or a sweep's reward-cost trade-off, into a PNG");
  auto* runs = c->add_option("--runs", o->runs, "Run folders (runs of the same env and agent, or sweep label, are averaged)");
  auto* t = c->add_option("--tradeoff", *tradeoff, "A sweep folder or results.csv: return against cost per task and agent");
  runs->excludes(t);
  c->add_option("--out", o->out_png, "PNG file to write")->required();
  c->add_option("--smooth", o->smooth, "Moving-average window in log rows (default 1 = off)");
  c->add_flag("--train", o->force_train, "Plot training episodes even when test rounds exist");
  c->callback([o, tradeoff] {
    if (!tradeoff->empty()) {
      std::string csv = *tradeoff;
      if (std::filesystem::is_directory(csv)) csv = usc::collect_sweep(csv, usc::read_manifest(csv)).csv;
      else if (!std::filesystem::exists(csv)) throw usc::UscError("--tradeoff: " + csv + ": no such sweep folder or results.csv");
      std::printf("%s\n", usc::plot_tradeoff(usc::read_csv_rows(csv), csv, o->out_png).c_str());
      return;
    }
    if (o->runs.empty()) throw usc::UscError("--runs is required (run folders), or --tradeoff with a sweep folder or results.csv");
    std::printf("%s\n", usc::plot_learning_curves(*o).c_str());
  });
});
}  // namespace
