#include "train/final_json.h"

#include <algorithm>
#include <cstdio>

#include "train/figures_json.h"

namespace usc {

nlohmann::json final_json(const TrainerState& s, const RunEnd& end) {
  nlohmann::json f;
  f["status"] = end.status;
  if (!end.message.empty()) f["message"] = end.message;
  f["env"] = s.env;
  f["agent"] = s.agent;
  f["seed"] = s.seed;
  f["cost_limit"] = end.cost_limit;
  f["total_env_steps"] = s.steps;
  f["episodes"] = s.episodes;
  f["updates"] = s.updates;
  f["final_test"] = s.has_test ? nlohmann::json(s.last_test) : nlohmann::json(nullptr);
  f["final_test_step"] = s.last_test_step;
  const int64_t nr = std::min<int64_t>(s.recent_n, static_cast<int64_t>(s.recent.size()));
  double rr = 0, rc = 0;
  for (int64_t i = 0; i < nr; ++i) { rr += s.recent[static_cast<size_t>(i)].ret; rc += s.recent[static_cast<size_t>(i)].cost; }
  f["train_last_episodes"] = {{"episodes", nr}, {"return_mean", nr ? number_or_null(rr / nr) : nullptr},
                              {"cost_mean", nr ? number_or_null(rc / nr) : nullptr}};
  f["lambda"] = number_or_null(end.lambda);
  f["filter_activations"] = end.filter_activations;
  f["filter_fallbacks"] = end.filter_fallbacks;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(end.parameter_hash));
  f["parameter_hash"] = hash;
  const TimeSplit& t = s.times;
  const double tot = t.total();
  const double train_time = tot - t.eval - t.checkpoint;
  f["wall_time_s"] = s.time_s;
  f["env_steps_per_s"] = tot > 0 ? s.steps / tot : 0.0;
  f["train_steps_per_s"] = train_time > 0 ? s.steps / train_time : 0.0;
  f["time_s"] = {{"env", t.env},   {"agent_act", t.agent_act}, {"agent_update", t.agent_update},
                 {"loop", t.loop}, {"eval", t.eval},           {"checkpoint", t.checkpoint}};
  f["loop_overhead_percent"] = t.loop_overhead_percent();
  f["checkpoint"] = end.checkpoint;
  return f;
}

}  // namespace usc
