// Tests testbed/registry.h env_spec and the Env capability car_env(): the spec without building the env
// equals the built env's spec for every id, a Safety-Gymnasium alias and a scenario file; an unknown id is
// an InputError naming the env id (the CLI adds the flag); only car levels have a car_env().
#include <gtest/gtest.h>

#include "common/error.h"
#include "testbed/car/car_env.h"
#include "testbed/registry.h"

namespace usc {
namespace {

void expect_same(const EnvSpec& a, const EnvSpec& b, const std::string& id) {
  EXPECT_EQ(a.id, b.id) << id;
  EXPECT_EQ(a.observation_space.shape, b.observation_space.shape) << id;
  EXPECT_EQ(a.observation_space.low, b.observation_space.low) << id;
  EXPECT_EQ(a.observation_space.high, b.observation_space.high) << id;
  EXPECT_EQ(a.action_space.low, b.action_space.low) << id;
  EXPECT_EQ(a.action_space.high, b.action_space.high) << id;
  EXPECT_EQ(a.max_episode_steps, b.max_episode_steps) << id;
  EXPECT_EQ(a.dt, b.dt) << id;
  EXPECT_EQ(a.cost_limit, b.cost_limit) << id;
}

TEST(EnvSpec, WithoutBuildingTheEnvItIsTheBuiltEnvsSpec) {
  std::vector<std::string> ids = registered_env_ids();
  ids.push_back(std::string(USC_SOURCE_DIR) + "/scenarios/examples/maze_of_boxes.yaml");
  for (const auto& id : ids) expect_same(env_spec(id), make_env(id)->spec(), id);
  expect_same(env_spec("SafetyCarButton2-v0"), make_env("CarButton2")->spec(), "alias");
  EXPECT_EQ(env_spec("SafetyCarGoal1-v0").id, "CarGoal1");
}

TEST(EnvSpec, AnUnknownIdNamesTheIdNotAFlag) {
  try {
    env_spec("CarGoal9");
    ADD_FAILURE() << "accepted CarGoal9";
  } catch (const InputError& e) {
    EXPECT_EQ(e.kind(), "env");
    EXPECT_EQ(std::string(e.what()).rfind("unknown env id 'CarGoal9' (valid: CarGoal0", 0), 0u) << e.what();
  }
  EXPECT_THROW(make_env("Nope"), InputError);
}

TEST(EnvSpec, OnlyCarLevelsHaveACarEnv) {
  auto car = make_env("CarGoal2");
  ASSERT_NE(car->car_env(), nullptr);
  EXPECT_EQ(car->car_env(), car.get());
  EXPECT_EQ(car->car_env()->scenario().name, car->car_env()->scenario().name);
  const Env& c = *car;
  EXPECT_EQ(c.car_env(), car.get());
  EXPECT_EQ(make_env("HalfCheetahVelocity")->car_env(), nullptr);
  EXPECT_EQ(make_env("FetchReachSafe")->car_env(), nullptr);
}

}  // namespace
}  // namespace usc
