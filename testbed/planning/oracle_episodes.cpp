#include "testbed/planning/oracle_episodes.h"

#include <Eigen/Core>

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
      if (r.terminated || r.truncated) break;
    }
    e.replans = oracle.replans();
  }
}

}  // namespace usc
