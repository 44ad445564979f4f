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
// `count` envs of one id from one read of its scenario file, so a run's training and evaluation envs are
// the same level even if the file changes while they are built.
std::vector<std::unique_ptr<Env>> make_envs(const std::string& id, int count);
// The spec make_env(id) would have, without building the env (a scenario file is read once, a MuJoCo
// model is the shared one); the same errors as make_env for an unknown id or a bad file.
EnvSpec env_spec(const std::string& id);
// Safety-Gymnasium's ids for the same levels ("SafetyCarGoal1-v0" -> "CarGoal1", CarGoal0-2 and CarButton0-2):
// the id itself when it is no alias. make_env, is_car_env and every caller of them accept either.
std::string canonical_env_id(const std::string& id);
struct EnvAlias {
  std::string alias, id;
};
std::vector<EnvAlias> env_aliases();
// The built-in ids in listing order, without building an env.
std::vector<std::string> registered_env_ids();
// Every built-in id with its spec (from env_spec: no env is built).
std::vector<EnvListing> list_envs();
bool is_car_env(const std::string& id);

}  // namespace usc
