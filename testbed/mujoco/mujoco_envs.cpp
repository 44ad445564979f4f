#include "testbed/mujoco/mujoco_envs.h"

#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/mujoco/half_cheetah_env.h"

namespace usc {

std::vector<std::string> mujoco_env_ids() { return {HalfCheetahEnv::kId, FetchReachEnv::kId}; }

std::unique_ptr<Env> make_mujoco_env(const std::string& id) {
  if (id == HalfCheetahEnv::kId) return std::make_unique<HalfCheetahEnv>();
  if (id == FetchReachEnv::kId) return std::make_unique<FetchReachEnv>();
  return nullptr;
}

}  // namespace usc
