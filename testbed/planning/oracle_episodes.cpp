#include "testbed/planning/oracle_episodes.h"

#include <Eigen/Core>

#include <cstring>

namespace usc {

void run_oracle_episodes(CarEnv& env, OraclePolicy& oracle, const std::vector<uint64_t>& seeds,
                         std::vector<OracleEpisode>& out) {
  out.assign(seeds.size(), OracleEpisode{});
  Eigen::VectorXd a(2);
  for (size_t j = 0; j < seeds.size(); ++j) {
    OracleEpisode& e = out[j];
    e.seed = seeds[j];
    env.reset(seeds[j]);
    oracle.reset();
    for (;;) {
      oracle.act(a.data());
      const StepResult& r = env.step(a);
      e.ret += r.reward;
      e.cost += r.cost;
      ++e.length;
      e.goals += r.info.goal_met ? 1 : 0;
      for (int i = 0; i < r.info.n_parts; ++i) {
        if (!(r.info.part_values[i] > 0.0)) continue;
        const char* n = r.info.part_names[i];
        int& c = !std::strcmp(n, "cost_hazards") ? e.hazard_steps
                 : !std::strcmp(n, "cost_gremlins") ? e.gremlin_steps
                 : !std::strcmp(n, "cost_buttons") ? e.button_steps : e.other_steps;
        ++c;
      }
      if (r.terminated || r.truncated) break;
    }
    e.replans = oracle.replans();
  }
}

}  // namespace usc
