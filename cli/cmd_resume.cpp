// `usc resume`: continues a run from its newest good checkpoint (docs/training.md).
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "train/run_setup.h"
#include "train/train_report.h"
#include "train/trainer.h"

namespace {
struct ResumeOpts {
  std::string run;
  int64_t steps = -1;
  bool json = false;
};

usc::cli::Registrar reg(22, [](CLI::App& app) {
  auto o = std::make_shared<ResumeOpts>();
  auto* c = app.add_subcommand("resume", "Continue a run from its last good checkpoint");
  c->add_option("--run", o->run, "Run folder")->required();
  c->add_option("--steps", o->steps, "New total env steps (default: the run's configured total)")->check(usc::cli::integer_at_least(1));
  c->add_flag("--json", o->json, "Print final.json as the last line");
  c->callback([o] {
    usc::install_stop_signal_handlers();
    std::optional<int64_t> steps;
    if (o->steps != -1) steps = o->steps;
    const nlohmann::json f = usc::resume_run(o->run, steps);
    std::printf("%s", usc::final_report_text(o->run, f).c_str());
    if (o->json) std::printf("%s\n", f.dump().c_str());
  });
});
}  // namespace
