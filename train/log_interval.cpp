#include "train/log_interval.h"

#include <cmath>

#include "train/figures_json.h"

namespace usc {

void LogInterval::add_episode(const EpisodeFigures& e) {
  ++episodes;
  ret += e.ret;
  cost += e.cost;
  len += e.length;
}

void LogInterval::add_update(const UpdateStatValues& v) {
  for (size_t i = 0; i < v.size(); ++i)
    if (std::isfinite(v[i])) { stat_sum[i] += v[i]; ++stat_n[i]; }
  ++updates;
}

void to_json(nlohmann::json& j, const LogInterval& iv) {
  j = {{"start_step", iv.start_step}, {"start_time", iv.start_time}, {"episodes", iv.episodes}, {"ret", iv.ret},
       {"cost", iv.cost},           {"len", iv.len},               {"stat_sum", iv.stat_sum},  {"stat_n", iv.stat_n},
       {"updates", iv.updates}};
}

namespace {
template <typename T>
void stat_array_from_json(const nlohmann::json& j, std::array<T, kUpdateStatCount>& a) {
  if (!j.is_array() || j.size() > a.size())
    throw nlohmann::json::type_error::create(302, "stat arrays: an array of at most " +
                                                      std::to_string(a.size()) + " numbers expected", &j);
  a.fill(T{});
  for (size_t i = 0; i < j.size(); ++i) a[i] = j[i].get<T>();
}
}  // namespace

void from_json(const nlohmann::json& j, LogInterval& iv) {
  j.at("start_step").get_to(iv.start_step);
  j.at("start_time").get_to(iv.start_time);
  j.at("episodes").get_to(iv.episodes);
  j.at("ret").get_to(iv.ret);
  j.at("cost").get_to(iv.cost);
  j.at("len").get_to(iv.len);
  stat_array_from_json(j.at("stat_sum"), iv.stat_sum);
  stat_array_from_json(j.at("stat_n"), iv.stat_n);
  j.at("updates").get_to(iv.updates);
}

double steps_per_s(const LogInterval& iv, const IntervalEnd& end) {
  const double dt = end.now - iv.start_time;
  const int64_t dsteps = end.steps - iv.start_step;
  return dt > 0 ? dsteps / dt : NAN;
}

ProgressRow progress_row(const LogInterval& iv, const IntervalEnd& end) {
  ProgressRow row;
  row.total_env_steps = end.steps;
  row.episodes = end.episodes;
  const double ne = iv.episodes;
  row.ep_ret = ne > 0 ? iv.ret / ne : NAN;
  row.ep_cost = ne > 0 ? iv.cost / ne : NAN;
  row.ep_len = ne > 0 ? iv.len / ne : NAN;
  const EvalSummary* t = end.test;
  row.test_ret = t ? t->return_mean : NAN;
  row.test_cost = t ? t->cost_mean : NAN;
  row.test_len = t ? t->length_mean : NAN;
  row.test_ret_std = t ? t->return_std : NAN;
  row.test_cost_std = t ? t->cost_std : NAN;
  row.lambda = end.lambda;
  row.time_s = end.now;
  row.fps = steps_per_s(iv, end);
  return row;
}

nlohmann::json metrics_record(const LogInterval& iv, const IntervalEnd& end) {
  const double dt = end.now - iv.start_time;
  nlohmann::json m;
  m["step"] = end.steps;
  m["episodes"] = end.episodes;
  m["updates"] = end.updates;
  m["time"] = end.now;
  m["lambda"] = end.lambda;
  for (size_t i = 0; i < kUpdateStatNames.size(); ++i) {
    if (i == kLambdaStat) continue;
    const bool sum = i == kRefinedStat;
    m[kUpdateStatNames[i]] = iv.stat_n[i] > 0 ? nlohmann::json(sum ? iv.stat_sum[i] : iv.stat_sum[i] / iv.stat_n[i])
                                              : nlohmann::json(nullptr);
  }
  m["updates_in_interval"] = iv.updates;
  m["filter_activations"] = end.filter_activations;
  m["filter_fallbacks"] = end.filter_fallbacks;
  m["replay_size"] = end.replay_size;
  m["steps_per_s"] = number_or_null(steps_per_s(iv, end));
  m["updates_per_s"] = number_or_null(dt > 0 ? iv.updates / dt : NAN);
  const TimeSplit& t = end.times;
  const double tot = t.total();
  m["time_fraction"] = {{"env", tot > 0 ? t.env / tot : 0.0},
                        {"agent_act", tot > 0 ? t.agent_act / tot : 0.0},
                        {"agent_update", tot > 0 ? t.agent_update / tot : 0.0},
                        {"loop", tot > 0 ? t.loop / tot : 0.0},
                        {"eval", tot > 0 ? t.eval / tot : 0.0},
                        {"checkpoint", tot > 0 ? t.checkpoint / tot : 0.0}};
  m["loop_overhead_percent"] = t.loop_overhead_percent();
  if (end.test) m["test"] = *end.test;
  return m;
}

}  // namespace usc
