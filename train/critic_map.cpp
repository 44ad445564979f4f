// The agent's Q_C map (critic_map.h).
#include "train/critic_map.h"

#include "common/error.h"
#include "metrics/predicted_map.h"
#include "testbed/car/car_env.h"

namespace usc {

void check_critic_probe(const std::string& probe) {
  if (probe != "policy" && probe != "mean" && probe != "max")
    throw InputError("probe", "probe: '" + probe + "' is not one of policy, mean, max");
}

MapSpec critic_map_spec(const Scenario& scenario, const CriticMapOptions& o) {
  MapSpec spec = default_map_spec(scenario, o.grid);
  spec.box = arena_extents(scenario);
  spec.headings = o.headings;
  if (o.heading) {
    spec.reduce = HeadingReduce::Fixed;
    spec.heading = *o.heading;
  } else {
    spec.reduce = o.reduce == "max" ? HeadingReduce::Max : HeadingReduce::Mean;
  }
  return spec;
}

Grid agent_cost_map(const CarEnv& env, Agent& agent, const MapSpec& spec, const std::string& probe) {
  check_critic_probe(probe);
  Agent* a = &agent;
  const BatchCritic critic = [a](const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) {
    out.resize(obs.cols());
    a->cost_values(obs, act, out);
  };
  const ActionProbe p = probe == "policy" ? ActionProbe::from_policy([a](const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) {
                          act.resize(a->act_dim(), obs.cols());
                          a->policy_actions(obs, act);
                        })
                        : probe == "max" ? ActionProbe::grid_max() : ActionProbe::grid_mean();
  return predicted_cost_map(env, spec, critic, p);
}

}  // namespace usc
