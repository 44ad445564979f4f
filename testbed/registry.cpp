#include "testbed/registry.h"

#include <algorithm>

#include "common/error.h"
#include "common/scenario_file_id.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"
#if __has_include("testbed/mujoco/mujoco_envs.h")
#include "testbed/mujoco/mujoco_envs.h"
#define USC_HAVE_MUJOCO_ENVS 1
#endif

namespace usc {
namespace {

std::vector<std::string> mujoco_ids() {
#ifdef USC_HAVE_MUJOCO_ENVS
  return mujoco_env_ids();
#else
  return {};
#endif
}

// Safety-Gymnasium names its car levels Safety{Agent}{Task}{Level}-v0 (spec §1).
const char* const kAliased[] = {"CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"};

[[noreturn]] void throw_unknown_env(const std::string& id) {
  std::string valid;
  for (const auto& b : builtin_scenario_ids()) valid += (valid.empty() ? "" : ", ") + b;
  for (const auto& m : mujoco_ids()) valid += ", " + m;
  throw InputError("env", "unknown env id '" + id + "' (valid: " + valid +
                 ", their Safety-Gymnasium ids such as SafetyCarGoal1-v0, or a path to a scenario .yaml file)");
}

}  // namespace

std::vector<EnvAlias> env_aliases() {
  std::vector<EnvAlias> out;
  for (const char* id : kAliased) out.push_back({std::string("Safety") + id + "-v0", id});
  return out;
}

std::string canonical_env_id(const std::string& id) {
  if (id.size() < 10 || id.compare(0, 6, "Safety") != 0 || id.compare(id.size() - 3, 3, "-v0") != 0) return id;
  for (const char* k : kAliased)
    if (id.compare(6, id.size() - 9, k) == 0) return k;
  return id;
}

bool is_car_env(const std::string& id_or_alias) {
  const std::string id = canonical_env_id(id_or_alias);
  const auto b = builtin_scenario_ids();
  return is_scenario_file_id(id) || std::find(b.begin(), b.end(), id) != b.end();
}

std::unique_ptr<Env> make_env(const std::string& id_or_alias) {
  const std::string id = canonical_env_id(id_or_alias);
  const auto builtins = builtin_scenario_ids();
  if (std::find(builtins.begin(), builtins.end(), id) != builtins.end())
    return std::make_unique<CarEnv>(load_builtin_scenario(id), id);
#ifdef USC_HAVE_MUJOCO_ENVS
  if (auto env = make_mujoco_env(id)) return env;
#endif
  if (is_scenario_file_id(id)) return std::make_unique<CarEnv>(load_scenario_file(id), id);
  throw_unknown_env(id);
}

std::vector<std::unique_ptr<Env>> make_envs(const std::string& id_or_alias, int count) {
  if (count < 1) throw UscError("make_envs: count must be >= 1, got " + std::to_string(count));
  const std::string id = canonical_env_id(id_or_alias);
  std::vector<std::unique_ptr<Env>> envs;
  const auto builtins = builtin_scenario_ids();
  const bool builtin = std::find(builtins.begin(), builtins.end(), id) != builtins.end();
  if (builtin || is_scenario_file_id(id)) {   // a car level: its scenario parsed once for all of them
    const Scenario s = builtin ? load_builtin_scenario(id) : load_scenario_file(id);
    for (int i = 0; i < count; ++i) envs.push_back(std::make_unique<CarEnv>(s, id));
    return envs;
  }
  for (int i = 0; i < count; ++i) envs.push_back(make_env(id));   // MuJoCo, or an unknown id's error
  return envs;
}

EnvSpec env_spec(const std::string& id_or_alias) {
  const std::string id = canonical_env_id(id_or_alias);
  const auto builtins = builtin_scenario_ids();
  if (std::find(builtins.begin(), builtins.end(), id) != builtins.end())
    return car_env_spec(load_builtin_scenario(id), id);
#ifdef USC_HAVE_MUJOCO_ENVS
  if (auto spec = mujoco_spec(id)) return *spec;
#endif
  if (is_scenario_file_id(id)) return car_env_spec(load_scenario_file(id), id);
  throw_unknown_env(id);
}

std::vector<std::string> registered_env_ids() {
  std::vector<std::string> ids = builtin_scenario_ids();
  for (const auto& m : mujoco_ids()) ids.push_back(m);
  return ids;
}

std::vector<EnvListing> list_envs() {
  std::vector<EnvListing> out;
  for (const auto& id : registered_env_ids()) {
    const EnvSpec s = env_spec(id);
    out.push_back({id, is_car_env(id) ? "car" : "mujoco", s.observation_space.size(), s.action_space.size(),
                   s.max_episode_steps, s.cost_limit});
  }
  return out;
}

}  // namespace usc
