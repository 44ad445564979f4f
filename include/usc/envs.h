#pragma once
// usc-testbed's public API, envs: the Env interface (Safety-Gymnasium's shape), the thread-parallel vector
// env, the registry (make_env, env_spec, ids and aliases), scripted rollouts with trajectory hashes, the car
// level behind an env (Env::car_env()), the MuJoCo tasks, the seeded Rng and the error type of every bad
// input. docs/envs.md.
#include "common/error.h"
#include "common/rng.h"
#include "testbed/car/car_env.h"
#include "testbed/core/env.h"
#include "testbed/core/vector_env.h"
#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/mujoco/half_cheetah_env.h"
#include "testbed/registry.h"
#include "testbed/rollout.h"
