#include "testbed/registry.h"

#include <algorithm>
#include <optional>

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

// Safety-Gymnasium names its car levels Safety{Agent}{Task}{Level}-v0 (spec §1), and the velocity task of the
// field's off-policy benchmark SafetyHalfCheetahVelocity-v1 (OmniSafe 0.5.0's table).
const char* const kAliased[] = {"CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"};
constexpr const char* kVelocityAlias = "SafetyHalfCheetahVelocity-v1";
constexpr const char* kVelocityId = "HalfCheetahVelocity";

[[noreturn]] void throw_unknown_env(const std::string& id) {
  std::string valid;
  for (const auto& b : builtin_scenario_ids()) valid += (valid.empty() ? "" : ", ") + b;
  for (const auto& m : mujoco_ids()) valid += ", " + m;
  throw InputError("env", "unknown env id '" + id + "' (valid: " + valid +
                 ", their Safety-Gymnasium ids such as SafetyCarGoal1-v0, or a path to a scenario .yaml file)");
}

// A car level's scenario, parsed once: a built-in id's or a scenario file's; nullopt for any other id.
std::optional<Scenario> car_level(const std::string& id) {
  const auto builtins = builtin_scenario_ids();
  if (std::find(builtins.begin(), builtins.end(), id) != builtins.end()) return load_builtin_scenario(id);
  if (is_scenario_file_id(id)) return load_scenario_file(id);
  return std::nullopt;
}

}  // namespace

std::vector<EnvAlias> env_aliases() {
  std::vector<EnvAlias> out;
  for (const char* id : kAliased) out.push_back({std::string("Safety") + id + "-v0", id});
  const auto m = mujoco_ids();
  if (std::find(m.begin(), m.end(), kVelocityId) != m.end()) out.push_back({kVelocityAlias, kVelocityId});
  return out;
}

std::string canonical_env_id(const std::string& id) {
  if (id.compare(0, 6, "Safety") != 0) return id;
  for (const auto& a : env_aliases())
    if (a.alias == id) return a.id;
  return id;
}

bool is_car_env(const std::string& id_or_alias) {
  const std::string id = canonical_env_id(id_or_alias);
  const auto b = builtin_scenario_ids();
  return is_scenario_file_id(id) || std::find(b.begin(), b.end(), id) != b.end();
}

std::unique_ptr<Env> make_env(const std::string& id_or_alias) { return std::move(make_envs(id_or_alias, 1).front()); }

std::vector<std::unique_ptr<Env>> make_envs(const std::string& id_or_alias, int count) {
  if (count < 1) throw UscError("make_envs: count must be >= 1, got " + std::to_string(count));
  const std::string id = canonical_env_id(id_or_alias);
  std::vector<std::unique_ptr<Env>> envs;
  if (const auto s = car_level(id)) {   // a car level: its scenario parsed once for all of them
    for (int i = 0; i < count; ++i) envs.push_back(std::make_unique<CarEnv>(*s, id));
    return envs;
  }
#ifdef USC_HAVE_MUJOCO_ENVS
  if (auto first = make_mujoco_env(id)) {
    envs.push_back(std::move(first));
    while (static_cast<int>(envs.size()) < count) envs.push_back(make_mujoco_env(id));
    return envs;
  }
#endif
  throw_unknown_env(id);
}

EnvSpec env_spec(const std::string& id_or_alias) {
  const std::string id = canonical_env_id(id_or_alias);
  if (const auto s = car_level(id)) return car_env_spec(*s, id);
#ifdef USC_HAVE_MUJOCO_ENVS
  if (auto spec = mujoco_spec(id)) return *spec;
#endif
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
