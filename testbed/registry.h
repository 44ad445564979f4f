#pragma once
// Builds an env from an id: a built-in car level ("CarGoal1"), a MuJoCo task
// ("HalfCheetahVelocity", "FetchReachSafe"), or a path to a scenario file (anything ending in
// .yaml/.yml or containing '/'). Unknown ids are a UscError listing the valid ones.
#include <memory>
#include <string>
#include <vector>

#include "testbed/core/env.h"

namespace usc {

struct EnvListing {
  std::string id;
  std::string family;   // "car" | "mujoco"
  int obs_dim = 0;
  int act_dim = 0;
  int max_episode_steps = 0;
  double cost_limit = 0.0;   // EnvSpec::cost_limit
};

std::unique_ptr<Env> make_env(const std::string& id);
// The built-in ids in listing order, without building an env (list_envs builds every one: MuJoCo warm-ups).
std::vector<std::string> registered_env_ids();
std::vector<EnvListing> list_envs();
bool is_car_env(const std::string& id);

}  // namespace usc
