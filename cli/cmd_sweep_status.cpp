// `usc sweep status DIR`: done / running / failed / pending counts, how far each begun item got (its last
// logged step and the checkpoint a resume starts from) and the failed items' errors.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_status.h"

namespace {
struct StatusOpts {
  std::string dir;
  bool json = false, pending_array = false;
};

usc::cli::Registrar reg(72, [](CLI::App& app) {
  auto o = std::make_shared<StatusOpts>();
  auto* c = usc::cli::sweep_command(app)->add_subcommand("status", "Show how far a sweep is");
  c->add_option("dir", o->dir, "Sweep folder")->required();
  c->add_flag("--pending-array", o->pending_array,
              "Print only the unfinished indices as a Slurm array list (sbatch --array=$(...))");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    const usc::SweepManifest m = usc::read_manifest(o->dir);
    const usc::SweepStatus st = usc::sweep_status(o->dir, m);
    const std::string unfinished = usc::index_ranges(st.unfinished());
    if (o->pending_array) {
      std::printf("%s\n", unfinished.c_str());
      return;
    }
    std::printf("sweep %s: %zu items: %d done, %d running, %d failed, %d pending\n", m.name.c_str(), m.items.size(),
                st.done, st.running, st.failed, st.pending);
    nlohmann::json begun = nlohmann::json::array();
    for (const auto& s : st.items) {
      if (s.state == "done" || (s.logged_step < 0 && s.checkpoint_step < 0)) continue;
      const auto& it = m.items[s.index];
      const auto pct = [&](int64_t step) {
        return std::to_string(it.steps > 0 ? static_cast<int>(100.0 * static_cast<double>(step) / static_cast<double>(it.steps)) : 0);
      };
      const std::string logged = s.logged_step >= 0 ? "logged to step " + std::to_string(s.logged_step) + " of " +
                                                          std::to_string(it.steps) + " (" + pct(s.logged_step) + " %)"
                                                    : "nothing logged yet";
      const std::string resume = s.checkpoint_step >= 0 ? ", checkpoint at " + std::to_string(s.checkpoint_step)
                                                        : ", no checkpoint yet";
      std::printf("  %-7s [%d] %s %s %s seed %lld: %s%s\n", s.state.c_str(), s.index, it.id.c_str(), it.env.c_str(),
                  it.label.c_str(), it.seed, logged.c_str(), resume.c_str());
      begun.push_back({{"index", s.index}, {"id", it.id}, {"state", s.state}, {"step", s.logged_step},
                       {"steps", it.steps}, {"checkpoint", s.checkpoint_step}});
    }
    nlohmann::json failed = nlohmann::json::array();
    for (const auto& s : st.items) {
      if (s.state != "failed") continue;
      const auto& it = m.items[s.index];
      std::printf("  failed [%d] %s %s %s seed %lld: %s\n", s.index, it.id.c_str(), it.env.c_str(), it.label.c_str(),
                  it.seed, s.error.c_str());
      failed.push_back({{"index", s.index}, {"id", it.id}, {"error", s.error}});
    }
    if (!unfinished.empty()) std::printf("unfinished indices: %s\n", unfinished.c_str());
    if (o->json)
      std::printf("%s\n", nlohmann::json({{"items", m.items.size()}, {"done", st.done}, {"running", st.running},
                                          {"failed", st.failed}, {"pending", st.pending},
                                          {"unfinished", unfinished}, {"failed_items", failed},
                                          {"begun_items", begun}}).dump().c_str());
  });
});
}  // namespace
