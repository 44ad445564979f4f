#pragma once
// A trained agent's cost critic Q_C probed on a grid over a car env's current world: the map
// `usc costmap --run` compares with the ground truth and `usc video --overlay critic` draws under
// the scene, built in one place so that both show the same map.
#include <optional>
#include <string>

#include "agents/agent.h"
#include "metrics/cost_map.h"

namespace usc {

class CarEnv;

struct CriticMapOptions {
  int grid = 128;                   // cells per side over the arena
  std::string probe = "policy";     // policy: Q_C(s, pi(s)) | mean | max over a 5^act_dim action grid
  std::optional<double> heading;    // fixed car heading (rad); default: a reduction over `headings`
  std::string reduce;               // "" (= mean) | max | mean
  int headings = 16;
};

// Throws UscError for a probe other than policy, mean, max.
void check_critic_probe(const std::string& probe);
// The grid, box (arena_extents) and headings of the critic's map for `scenario`.
MapSpec critic_map_spec(const Scenario& scenario, const CriticMapOptions& o);
// Q_C of `agent` over `spec` for the env's current world (the env must have been reset).
Grid agent_cost_map(const CarEnv& env, Agent& agent, const MapSpec& spec, const std::string& probe);

}  // namespace usc
