// The env's hazard cost is the hazard field's cost: at every step of a random rollout in every
// level (point mode, and footprint mode), cost_hazards equals an independently built field's
// graded cost at the car's pose and sim time, bit for bit.
#include <gtest/gtest.h>

#include "common/rng.h"
#include "testbed/hazard/hazard_field.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

void check_rollout(Scenario sc, const std::string& id, uint64_t seed, int steps, int* hazard_steps) {
  CarEnv env(std::move(sc), id);
  env.reset(seed);
  HazardField field(env.scenario(), env.layout());
  Rng rng(seed + 100);
  Eigen::VectorXd a(2);
  for (int t = 0; t < steps; ++t) {
    // Mostly forward with random steering, so the car crosses the arena.
    a << rng.uniform(-0.2, 1.0), rng.uniform(-0.2, 1.0);
    const StepResult& r = env.step(a);
    field.set_time(env.sim_time());
    const HazardQuery q = field.at(env.car_pose(), env.scenario().hazard_mode);
    const auto part = r.info.part("cost_hazards");
    if (field.size() == 0) { ASSERT_FALSE(part.has_value() && *part != 0.0); continue; }
    ASSERT_TRUE(part.has_value()) << id;
    ASSERT_EQ(*part, q.graded) << id << " step " << t;
    if (q.indicator > 0) {
      ++*hazard_steps;
      if (env.scenario().cost_mode == CostMode::Indicator) { ASSERT_EQ(r.cost, 1.0); }
    }
    if (r.terminated || r.truncated) { env.reset(); field = HazardField(env.scenario(), env.layout()); }
  }
}

TEST(EnvCost, EqualsFieldCostAtEveryStepOfARandomRolloutInEveryLevel) {
  int hazard_steps = 0;
  for (const std::string& id : builtin_scenario_ids())
    for (uint64_t seed : {1ull, 2ull}) check_rollout(load_builtin_scenario(id), id, seed, 400, &hazard_steps);
  EXPECT_GT(hazard_steps, 0);  // the rollouts really enter hazards
}

TEST(EnvCost, FootprintModeAndMovingHazardsToo) {
  int hazard_steps = 0;
  for (const char* id : {"CarGoal1", "CarButton2"}) {
    Scenario sc = load_builtin_scenario(id);
    sc.hazard_mode = HazardMode::Footprint;
    for (auto& g : sc.groups)
      if (g.kind == ObjectKind::Hazard) { g.motion.type = Motion::Type::Circle; g.motion.radius = 0.3; }
    check_rollout(sc, id, 3, 400, &hazard_steps);
  }
  const Scenario maze = load_scenario(std::string(USC_SOURCE_DIR) + "/scenarios/examples/maze_of_boxes.yaml");
  check_rollout(maze, "maze", 4, 400, &hazard_steps);
  EXPECT_GT(hazard_steps, 0);
}

}  // namespace
}  // namespace usc
