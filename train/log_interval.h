#pragma once
// One log interval of the training loop: the sums it gathers (training episodes that ended in it,
// the statistics of its updates) and, at its end, the progress.csv row and the metrics.jsonl
// record they become (docs/training.md "Run folder").
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>

#include "train/evaluate.h"
#include "train/run_log.h"
#include "train/time_split.h"
#include "train/update_stat_fields.h"

namespace usc {

// The member names are the keys of "interval" in trainer.json.
struct LogInterval {
  int64_t start_step = 0;
  double start_time = 0.0;
  int episodes = 0;
  double ret = 0.0, cost = 0.0, len = 0.0;        // sums over the episodes that ended
  UpdateStatValues stat_sum{};                    // sums of the finite values, per field
  std::array<int64_t, kUpdateStatCount> stat_n{}; // how many finite values, per field
  int64_t updates = 0;

  void add_episode(const EpisodeFigures& e);
  void add_update(const UpdateStatValues& v);     // non-finite values are skipped
};
// By hand rather than by the nlohmann macro: a checkpoint of a build with fewer update statistics has
// shorter stat arrays, and the fields it lacks start from nothing (sum 0, count 0).
void to_json(nlohmann::json& j, const LogInterval& iv);
void from_json(const nlohmann::json& j, LogInterval& iv);

// The loop's figures when an interval ends.
struct IntervalEnd {
  int64_t steps = 0, episodes = 0, updates = 0;
  double now = 0.0;                               // run seconds
  double lambda = 0.0;
  const EvalSummary* test = nullptr;              // the test round at this step, if any
  int64_t filter_activations = 0, filter_fallbacks = 0;
  int replay_size = 0;
  TimeSplit times;
};

// Env steps per second over the interval (NaN for an interval of no time).
double steps_per_s(const LogInterval& iv, const IntervalEnd& end);
ProgressRow progress_row(const LogInterval& iv, const IntervalEnd& end);
nlohmann::json metrics_record(const LogInterval& iv, const IntervalEnd& end);

}  // namespace usc
