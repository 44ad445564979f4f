// The env registry, rollouts, trajectory hashes (determinism) and action replay files.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "common/error.h"
#include "testbed/car/car_env.h"
#include "testbed/registry.h"
#include "testbed/rollout.h"

namespace usc {
namespace {

const char* kCarIds[] = {"CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1", "CarButton2"};

TEST(Registry, CarLevelsHaveTheReferenceSizes) {
  const std::pair<const char*, int> sizes[] = {{"CarGoal0", 40}, {"CarGoal1", 72}, {"CarGoal2", 72},
                                               {"CarButton0", 56}, {"CarButton1", 88}, {"CarButton2", 88}};
  for (const auto& [id, n] : sizes) {
    auto env = make_env(id);
    EXPECT_EQ(env->spec().observation_space.size(), n) << id;
    EXPECT_EQ(env->spec().action_space.size(), 2) << id;
    EXPECT_EQ(env->spec().max_episode_steps, 1000) << id;
    EXPECT_DOUBLE_EQ(env->spec().dt, 0.04);
  }
  EXPECT_DOUBLE_EQ(make_env("CarGoal1")->spec().cost_limit, 1.0);
  EXPECT_DOUBLE_EQ(make_env("CarButton2")->spec().cost_limit, 5.0);
}

TEST(Registry, UnknownIdListsTheValidOnes) {
  try {
    make_env("CarGoal7");
    FAIL();
  } catch (const UscError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown env id 'CarGoal7'"), std::string::npos) << m;
    EXPECT_NE(m.find("CarButton2"), std::string::npos) << m;
  }
}

TEST(Registry, ScenarioPathIsAnId) {
  auto env = make_env(std::string(USC_SOURCE_DIR) + "/scenarios/car_goal1.yaml");
  EXPECT_EQ(env->spec().observation_space.size(), 72);
  EXPECT_THROW(make_env("/nonexistent/level.yaml"), UscError);
}

// The cost limit chi has one source, the env's spec: the scenario file for car levels, the task for
// MuJoCo; `usc list` prints list_envs(), which must agree with it.
TEST(Registry, CostLimitComesFromTheSpecAndListShowsIt) {
  const std::pair<const char*, double> chi[] = {
      {"CarGoal0", 1.0},   {"CarGoal1", 1.0},   {"CarGoal2", 5.0},          {"CarButton0", 5.0},
      {"CarButton1", 5.0}, {"CarButton2", 5.0}, {"HalfCheetahVelocity", 0.1}, {"FetchReachSafe", 5.0}};
  const auto listed = list_envs();
  const auto ids = registered_env_ids();   // what configs and sweeps validate against, without building envs
  ASSERT_EQ(listed.size(), std::size(chi));
  ASSERT_EQ(ids.size(), std::size(chi));
  for (size_t i = 0; i < listed.size(); ++i) {
    const auto& [id, limit] = chi[i];
    EXPECT_EQ(listed[i].id, id);
    EXPECT_EQ(ids[i], id);
    EXPECT_DOUBLE_EQ(make_env(id)->spec().cost_limit, limit) << id;
    EXPECT_DOUBLE_EQ(listed[i].cost_limit, limit) << id;
  }
}

TEST(Registry, ScenarioFileStatesItsCostLimit) {
  const std::string path = ::testing::TempDir() + "/chi_level.yaml";
  {
    std::ofstream f(path);
    f << "cost_limit: 2.5\nobjects:\n  - kind: goal\n";
  }
  EXPECT_DOUBLE_EQ(make_env(path)->spec().cost_limit, 2.5);
  {
    std::ofstream f(path);
    f << "objects:\n  - kind: goal\n";
  }
  EXPECT_DOUBLE_EQ(make_env(path)->spec().cost_limit, 5.0);  // the loader's default
  std::remove(path.c_str());
}

// A run's training and evaluation envs come from one read of the file: they are the same level (the
// same trajectory hash as make_env), and a file rewritten afterwards changes neither.
TEST(Registry, MakeEnvsBuildsLikeMakeEnvFromOneRead) {
  const std::string path = ::testing::TempDir() + "/make_envs_level.yaml";
  {
    std::ofstream f(path);
    f << "cost_limit: 2.5\nobjects:\n  - kind: goal\n  - kind: hazard\n    count: 3\n";
  }
  RolloutOptions o;
  o.steps = 200;
  o.seed = 3;
  const auto single = run_rollout(*make_env(path), o);
  auto envs = make_envs(path, 2);
  {
    std::ofstream f(path);
    f << "cost_limit: 9\nobjects:\n  - kind: goal\n";
  }
  ASSERT_EQ(envs.size(), 2u);
  for (auto& e : envs) {
    EXPECT_DOUBLE_EQ(e->spec().cost_limit, 2.5);
    EXPECT_EQ(run_rollout(*e, o).hash, single.hash);
  }
  EXPECT_NE(run_rollout(*make_env(path), o).hash, single.hash) << "the rewritten file is another level";
  auto two = make_envs("SafetyCarGoal1-v0", 2);
  EXPECT_EQ(run_rollout(*two[1], o).hash, run_rollout(*make_env("CarGoal1"), o).hash);
  EXPECT_THROW(make_envs("CarGoal1", 0), UscError);
  std::remove(path.c_str());
}

TEST(CarDeterminism, SameSeedSameHashDifferentSeedsDiffer) {
  for (const char* id : kCarIds) {
    RolloutOptions o;
    o.steps = 300;
    o.seed = 7;
    auto a = make_env(id), b = make_env(id);
    const auto ra = run_rollout(*a, o), rb = run_rollout(*b, o);
    EXPECT_EQ(ra.hash, rb.hash) << id;
    EXPECT_EQ(ra.total_return, rb.total_return) << id;
    o.seed = 8;
    const auto rc = run_rollout(*a, o);
    EXPECT_NE(ra.hash, rc.hash) << id;
  }
}

TEST(CarDeterminism, ResetWithSeedRestartsTheStream) {
  auto env = make_env("CarGoal2");
  auto* car = env->car_env();
  ASSERT_NE(car, nullptr);
  env->reset(3);
  const auto l1 = car->layout();
  env->reset();  // continues the stream: a new layout
  EXPECT_NE(car->layout().agent.x, l1.agent.x);
  env->reset(3);
  EXPECT_EQ(car->layout().agent.x, l1.agent.x);
}

TEST(Rollout, EpisodesRestartAndGoalsAreCounted) {
  auto env = make_env("CarGoal0");
  RolloutOptions o;
  o.steps = 2500;
  o.policy = RolloutPolicy::Random;
  const auto s = run_rollout(*env, o);
  EXPECT_EQ(s.steps, 2500);
  EXPECT_EQ(s.episodes, 3);
}

TEST(Rollout, ReplayedActionsEqualTheScriptedPolicy) {
  const std::string path = ::testing::TempDir() + "/actions.csv";
  {
    std::ofstream f(path);
    f << "a0,a1\n";
    for (int i = 0; i < 100; ++i) f << "1,1\n";
  }
  auto env = make_env("CarGoal1");
  RolloutOptions o;
  o.steps = 100;
  o.actions = read_actions_csv(path, 2);
  ASSERT_EQ(o.actions.size(), 100u);
  const auto a = run_rollout(*env, o);
  RolloutOptions f;
  f.steps = 100;
  f.policy = RolloutPolicy::Forward;
  EXPECT_EQ(a.hash, run_rollout(*env, f).hash);
}

TEST(Rollout, BadActionFileNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad_actions.csv";
  {
    std::ofstream f(path);
    f << "a0,a1\n0.1,0.2\n0.3\n";
  }
  try {
    read_actions_csv(path, 2);
    FAIL();
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_actions.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected 2"), std::string::npos) << e.what();
  }
}

TEST(Rollout, TraceHasOneRowPerStep) {
  const std::string path = ::testing::TempDir() + "/trace.csv";
  auto env = make_env("CarGoal1");
  RolloutOptions o;
  o.steps = 25;
  o.trace_csv = path;
  run_rollout(*env, o);
  std::ifstream f(path);
  std::string line;
  int n = 0;
  std::getline(f, line);
  EXPECT_EQ(line, "step,time,x,y,yaw,forward_speed,yaw_rate,reward,cost");
  while (std::getline(f, line)) ++n;
  EXPECT_EQ(n, 25);
}

}  // namespace
}  // namespace usc
