#include "train/eval_files.h"

#include <cstdio>

#include "common/atomic_file.h"

namespace usc {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string eval_csv_text(const std::vector<EpisodeFigures>& figures, const std::vector<EpisodeDetail>& details,
                          int episodes) {
  // The cost-part columns: every part any episode reported, in the order first seen.
  std::vector<const char*> parts;
  for (int j = 0; j < episodes; ++j)
    for (int k = 0; k < details[j].n_parts; ++k) {
      bool seen = false;
      for (const char* p : parts) seen = seen || std::string(p) == details[j].part_names[k];
      if (!seen) parts.push_back(details[j].part_names[k]);
    }
  std::string s = "episode,seed,return,cost,length,goals";
  for (const char* p : parts) s += std::string(",") + p;
  s += "\n";
  for (int j = 0; j < episodes; ++j) {
    const EpisodeFigures& f = figures[j];
    const EpisodeDetail& d = details[j];
    s += std::to_string(j) + "," + std::to_string(d.seed) + "," + num(f.ret) + "," + num(f.cost) + "," +
         std::to_string(f.length) + "," + std::to_string(d.goals);
    for (const char* p : parts) {
      double v = 0.0;
      for (int k = 0; k < d.n_parts; ++k)
        if (std::string(p) == d.part_names[k]) v = d.part_sums[k];
      s += "," + num(v);
    }
    s += "\n";
  }
  return s;
}

nlohmann::json eval_figures_json(const EvalSummary& s, const CostTail& tail) {
  return {{"episodes", s.episodes},   {"return_mean", s.return_mean}, {"return_std", s.return_std},
          {"cost_mean", s.cost_mean}, {"cost_std", s.cost_std},       {"cost_median", tail.median},
          {"cost_above_limit", tail.above_limit}, {"length_mean", s.length_mean}};
}

nlohmann::json eval_summary_json(const EvalSummary& s, const CostTail& tail, double cost_limit, uint64_t seed,
                                 const std::string& agent_file) {
  nlohmann::json j = eval_figures_json(s, tail);
  j.update({{"cost_limit", cost_limit},
            {"seed", seed},
            {"agent_file", agent_file},
            {"std", "population (ddof 0) over the episodes"},
            {"cost_above_limit_means", "share of episodes with cost > cost_limit"}});
  return j;
}

void write_eval_files(const std::string& run_dir, const Evaluator& ev, const EvalSummary& s, const CostTail& tail,
                      double cost_limit, uint64_t seed, const std::string& agent_file) {
  write_file_atomic(run_dir + "/eval.csv", eval_csv_text(ev.episodes(), ev.details(), s.episodes));
  write_file_atomic(run_dir + "/eval.json",
                    eval_summary_json(s, tail, cost_limit, seed, agent_file).dump(1) + "\n");
}

}  // namespace usc
