#include "testbed/mujoco/mujoco_envs.h"

#include <mujoco/mujoco.h>

#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/mujoco/half_cheetah_env.h"
#include "testbed/mujoco/mujoco_model.h"

namespace usc {

std::vector<std::string> mujoco_env_ids() { return {HalfCheetahEnv::kId, FetchReachEnv::kId}; }

std::unique_ptr<Env> make_mujoco_env(const std::string& id) {
  if (id == HalfCheetahEnv::kId) return std::make_unique<HalfCheetahEnv>();
  if (id == FetchReachEnv::kId) return std::make_unique<FetchReachEnv>();
  return nullptr;
}

std::optional<EnvSpec> mujoco_spec(const std::string& id) {
  if (id == HalfCheetahEnv::kId)
    return mujoco_env_spec(HalfCheetahEnv::task_spec({}), shared_mujoco_model(HalfCheetahEnv::kModelFile)->opt.timestep);
  if (id == FetchReachEnv::kId)
    return mujoco_env_spec(FetchReachEnv::task_spec({}), shared_mujoco_model(FetchReachEnv::kModelFile)->opt.timestep);
  return std::nullopt;
}

}  // namespace usc
