// `usc plot`: learning curves of one or more runs (return and cost vs env steps, mean +- std over seeds).
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "train/plot_curves.h"

namespace {
usc::cli::Registrar reg(26, [](CLI::App& app) {
  auto o = std::make_shared<usc::PlotOptions>();
  auto* c = app.add_subcommand("plot", "Plot learning curves of runs into a PNG");
  c->add_option("--runs", o->runs, "Run folders (runs of the same env and agent are averaged)")->required();
  c->add_option("--out", o->out_png, "PNG file to write")->required();
  c->add_option("--smooth", o->smooth, "Moving-average window in log rows (default 1 = off)");
  c->add_flag("--train", o->force_train, "Plot training episodes even when test rounds exist");
  c->callback([o] { std::printf("%s\n", usc::plot_learning_curves(*o).c_str()); });
});
}  // namespace
