#pragma once
// The MuJoCo tasks as seen by the env registry: ids and a factory with default options.
// Models are read from mujoco_model_dir() ($USC_MODEL_DIR, else <source>/models) and shared
// read-only between all envs of an id.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "testbed/core/env.h"

namespace usc {

// {"HalfCheetahVelocity", "FetchReachSafe"}
std::vector<std::string> mujoco_env_ids();
// A new env for one of mujoco_env_ids(); nullptr for any other id. Throws UscError when the
// model file is missing or malformed (the message names the path and MuJoCo's reason).
std::unique_ptr<Env> make_mujoco_env(const std::string& id);
// The spec such an env has, from its task declaration and its shared model, without an mjData;
// nullopt for any other id.
std::optional<EnvSpec> mujoco_spec(const std::string& id);

}  // namespace usc
