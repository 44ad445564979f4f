#pragma once
// Where a training run's wall time went. The loop measures each phase; final.json reports the
// seconds, metrics.jsonl the running fractions, and trainer.json keeps them across a resume.
#include <nlohmann/json.hpp>

namespace usc {

struct TimeSplit {
  double env = 0.0;           // env.step and env.reset of training episodes
  double agent_act = 0.0;     // agent.act / random_action
  double agent_update = 0.0;  // agent.store + agent.update
  double loop = 0.0;          // everything else in the loop: conversions, checks, bookkeeping, logs
  double eval = 0.0;          // test rounds
  double checkpoint = 0.0;    // checkpoint writing
  double total() const { return env + agent_act + agent_update + loop + eval + checkpoint; }
  // Share of the time spent in the loop itself (not env, agent, test rounds, checkpoints), in %.
  double loop_overhead_percent() const {
    const double t = total();
    return t > 0 ? 100.0 * loop / t : 0.0;
  }
};

// trainer.json keeps the six figures as one array, in the order of the fields above.
inline void to_json(nlohmann::json& j, const TimeSplit& t) {
  j = {t.env, t.agent_act, t.agent_update, t.loop, t.eval, t.checkpoint};
}
inline void from_json(const nlohmann::json& j, TimeSplit& t) {
  const auto a = j.get<std::array<double, 6>>();
  t = {a[0], a[1], a[2], a[3], a[4], a[5]};
}

}  // namespace usc
