#pragma once
// What `usc eval` leaves in the run folder: eval.csv, one row per episode (episode, seed, return,
// cost, length, goals and the sum of each cost part), and eval.json, the summary (mean ± std over the
// episodes). Means and stds over seeds come from many runs' eval.csv (or a sweep's results.csv).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "train/evaluate.h"

namespace usc {

std::string eval_csv_text(const std::vector<EpisodeFigures>& figures, const std::vector<EpisodeDetail>& details,
                          int episodes);
// The figures every evaluation reports, in one place (eval.json, a sweep item's result.json, `usc eval
// --json`): episodes, return_mean/std, cost_mean/std, cost_median, cost_above_limit, length_mean.
nlohmann::json eval_figures_json(const EvalSummary& s, const CostTail& tail);
// eval.json: the figures plus cost_limit, seed, agent_file and what the std and the share mean.
nlohmann::json eval_summary_json(const EvalSummary& s, const CostTail& tail, double cost_limit, uint64_t seed,
                                 const std::string& agent_file);
// Writes RUN/eval.csv and RUN/eval.json atomically.
void write_eval_files(const std::string& run_dir, const Evaluator& ev, const EvalSummary& s, const CostTail& tail,
                      double cost_limit, uint64_t seed, const std::string& agent_file);

}  // namespace usc
