// Tests sweep/sweep_grid.{h,cpp} and sweep/sweep_plan.{h,cpp}: grid files, their errors, the
// expansion order and the stable item ids.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "common/error.h"
#include "sweep/sweep_grid.h"
#include "sweep/sweep_plan.h"
#include "tests/scoped_env.h"
#include "tests/sweep/fresh_dir.h"

namespace usc {
namespace {

const char* kGrid = R"(name: t
envs: [CarGoal1, CarGoal2]
agents: [sc, usc]
seeds: [0, 1, 2]
steps: 5000
set: {agent.lambda.max: 10, agent.critic_hidden: [16, 16]}
variants:
  usc-cons: {agent: usc, set: {agent.usc.penalty_sign: -1}}
eval: {episodes: 3}
costmap: {layouts: 2, grid: 32}
)";

std::string error_of(const std::string& text) {
  try {
    plan_sweep(parse_grid(text, "g.yaml"));
  } catch (const UscError& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Parsing

TEST(SweepGrid, ParsesEveryKey) {
  const GridSpec g = parse_grid(kGrid, "dir/g.yaml");
  EXPECT_EQ(g.name, "t");
  EXPECT_EQ(g.envs, (std::vector<std::string>{"CarGoal1", "CarGoal2"}));
  EXPECT_EQ(g.agents, (std::vector<std::string>{"sc", "usc"}));
  EXPECT_EQ(g.seeds, (std::vector<long long>{0, 1, 2}));
  EXPECT_EQ(g.steps, 5000);
  EXPECT_EQ(g.sets, (std::vector<std::string>{"agent.lambda.max=10", "agent.critic_hidden=[16, 16]"}));
  EXPECT_EQ(g.set_lines, (std::vector<int>{6, 6}));
  ASSERT_EQ(g.variants.size(), 1u);
  EXPECT_EQ(g.variants[0].name, "usc-cons");
  EXPECT_EQ(g.variants[0].agent, "usc");
  EXPECT_EQ(g.variants[0].sets, (std::vector<std::string>{"agent.usc.penalty_sign=-1"}));
  EXPECT_EQ(g.eval_episodes, 3);
  EXPECT_EQ(g.costmap_layouts, 2);
  EXPECT_EQ(g.costmap_grid, 32);
}

TEST(SweepGrid, ScenarioPathsAreRelativeToTheGridFile) {
  const GridSpec g =
      parse_grid("envs: [levels/a.yaml, CarGoal1, b.yml]\nagents: [sc]\nseeds: [0]\nconfig: c.yaml\n", "exp/g.yaml");
  EXPECT_EQ(g.envs[0], "exp/levels/a.yaml");
  EXPECT_EQ(g.envs[1], "CarGoal1");
  EXPECT_EQ(g.envs[2], "exp/b.yml");  // .yml is a scenario file here too, as for `--env`
  EXPECT_EQ(g.config_file, "exp/c.yaml");
  EXPECT_EQ(g.name, "g");  // the file's stem when no name is given
}

TEST(SweepGrid, ErrorsNameFileLineAndField) {
  const std::string base = "envs: [CarGoal1]\nagents: [sc]\nseeds: [0]\n";
  EXPECT_EQ(error_of(base + "stepz: 3\n"), "g.yaml:4:1: stepz: unknown key; did you mean 'steps'? (valid: name, envs, agents, seeds, steps, config, set, variants, eval, costmap)")
      << "the reader's unknown-key message";
  EXPECT_NE(error_of("envs: [CarGoal1]\nagents: [sc, dqn]\nseeds: [0]\n").find("g.yaml:2:"), std::string::npos);
  EXPECT_NE(error_of("envs: [CarGoal1]\nagents: [sc]\nseeds: [0, 0]\n").find("seed listed twice"), std::string::npos);
  EXPECT_NE(error_of("agents: [sc]\nseeds: [0]\n").find("envs"), std::string::npos);
  EXPECT_NE(error_of("envs: [CarGoal1]\nseeds: [0]\n").find("no runs"), std::string::npos);
  EXPECT_NE(error_of(base + "steps: -5\n").find("g.yaml:4:"), std::string::npos);
  EXPECT_NE(error_of(base + "variants: {sc: {agent: sc}}\n").find("may not reuse an agent's name"), std::string::npos);
  EXPECT_NE(error_of(base + "eval: {episodes: 0}\n").find("g.yaml:4:"), std::string::npos);
  EXPECT_NE(error_of("envs: [CarGoal1\n").find("invalid YAML"), std::string::npos);
}

TEST(SweepGrid, BadSettingsAreReportedAtTheirLine) {
  const std::string e = error_of("envs: [CarGoal1]\nagents: [sc]\nseeds: [0]\nset:\n  agent.batch: 64\n  agent.lamda.max: 3\n");
  EXPECT_EQ(e.rfind("g.yaml:6: set.agent.lamda.max: ", 0), 0u) << e;
  const std::string v = error_of("envs: [CarGoal1]\nagents: [sc]\nseeds: [0]\nvariants:\n  x:\n    agent: usc\n    set: {agent.batch: -1}\n");
  EXPECT_EQ(v.rfind("g.yaml:7: variants.x.set.agent.batch: ", 0), 0u) << v;
}

// lambda.init alone is above the default lambda.max (0.05); with the grid's lambda.max it is valid, without it
// the error is at its own line.
TEST(SweepGrid, ASettingValidOnlyWithItsRowsOtherSettingsPlans) {
  const std::string head = "envs: [CarGoal1]\nagents: []\nseeds: [0]\n";
  const GridSpec g = parse_grid(head + "set: {agent.lambda.max: 10}\nvariants:\n  x: {agent: sc, set: {agent.lambda.init: 0.3}}\n",
                                "g.yaml");
  const SweepManifest m = plan_sweep(g);
  ASSERT_EQ(m.items.size(), 1u);
  const std::string e = error_of(head + "variants:\n  x: {agent: sc, set: {agent.lambda.init: 0.3}}\n");
  EXPECT_EQ(e.rfind("g.yaml:5: variants.x.set.agent.lambda.init: ", 0), 0u) << e;
  EXPECT_NE(e.find("larger than lambda.max"), std::string::npos) << e;
}

// A row that fails without any of its settings (here: no MuJoCo model where USC_MODEL_DIR points) is not blamed
// on the first setting of its variant.
TEST(SweepGrid, AFailureWithoutAnySettingIsNotBlamedOnASetting) {
  const std::string dir = fresh_sweep_dir("grid", "no_models");
  std::string e;
  {
    const ScopedEnv models("USC_MODEL_DIR", dir);
    e = error_of("envs: [HalfCheetahVelocity]\nagents: []\nseeds: [0]\nvariants:\n  x: {agent: usc, set: {agent.batch: 64}}\n");
  }
  std::filesystem::remove_all(dir);
  EXPECT_NE(e.find("cannot load MuJoCo model"), std::string::npos) << e;
  EXPECT_EQ(e.find("variants.x.set"), std::string::npos) << e;
}

TEST(SweepGrid, UnknownEnvAndCostMapsOfAMujocoTaskAreErrors) {
  EXPECT_NE(error_of("envs: [CarGoal9]\nagents: [sc]\nseeds: [0]\n").find("CarGoal9"), std::string::npos);
  EXPECT_NE(error_of("envs: [FetchReachSafe]\nagents: [sc]\nseeds: [0]\ncostmap: {layouts: 1}\n").find("not a car level"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Planning and ids

TEST(SweepPlan, ExpandsEnvsThenRowsThenSeeds) {
  const SweepManifest m = plan_sweep(parse_grid(kGrid, "g.yaml"));
  ASSERT_EQ(m.items.size(), 2u * 3u * 3u);
  EXPECT_EQ(m.items[0].env, "CarGoal1");
  EXPECT_EQ(m.items[0].label, "sc");
  EXPECT_EQ(m.items[3].label, "usc");
  EXPECT_EQ(m.items[6].label, "usc-cons");
  EXPECT_EQ(m.items[6].agent, "usc");
  EXPECT_EQ(m.items[6].sets.back(), "agent.usc.penalty_sign=-1");
  EXPECT_EQ(m.items[9].env, "CarGoal2");
  for (size_t i = 0; i < m.items.size(); ++i) {
    EXPECT_EQ(m.items[i].index, static_cast<int>(i));
    EXPECT_EQ(m.items[i].seed, static_cast<long long>(i % 3));
    EXPECT_EQ(m.items[i].steps, 5000);
    EXPECT_EQ(m.items[i].id.size(), 16u);
  }
  std::set<std::string> ids;
  for (const auto& it : m.items) ids.insert(it.id);
  EXPECT_EQ(ids.size(), m.items.size()) << "every item has its own id";
}

TEST(SweepPlan, SamePlanSameIdsAndOneEditedSeedChangesOneId) {
  const SweepManifest a = plan_sweep(parse_grid(kGrid, "g.yaml"));
  const SweepManifest b = plan_sweep(parse_grid(kGrid, "elsewhere/g2.yaml"));
  for (size_t i = 0; i < a.items.size(); ++i) EXPECT_EQ(a.items[i].id, b.items[i].id);
  std::string edited = kGrid;
  edited.replace(edited.find("seeds: [0, 1, 2]"), 16, "seeds: [0, 1, 7]");
  const SweepManifest c = plan_sweep(parse_grid(edited, "g.yaml"));
  std::set<std::string> before, after;
  for (const auto& it : a.items) before.insert(it.id);
  for (const auto& it : c.items) after.insert(it.id);
  int changed = 0;
  for (const auto& id : after) changed += before.count(id) ? 0 : 1;
  EXPECT_EQ(changed, 6) << "seed 2 -> 7 changes the 6 items of that seed (2 envs x 3 rows), no other";
}

TEST(SweepPlan, SettingsThatChangeTheRunChangeTheIdButTheirSpellingDoesNot) {
  const std::string base = "envs: [CarGoal1]\nagents: [sc]\nseeds: [0]\n";
  const auto id = [](const std::string& t) { return plan_sweep(parse_grid(t, "g.yaml")).items[0].id; };
  EXPECT_NE(id(base), id(base + "set: {agent.batch: 64}\n"));
  EXPECT_EQ(id(base + "set: {agent.batch: 64}\n"), id(base + "set: {agent.batch: 64.0}\n"));
  EXPECT_EQ(id(base + "steps: 100000\n"), id(base)) << "100000 is the default: the same run";
  EXPECT_EQ(id(base + "set: {train.progress: none}\n"), id(base)) << "how progress is shown is not the run";
}

TEST(SweepPlan, RecomputedIdMatchesAndManifestRoundTrips) {
  const SweepManifest m = plan_sweep(parse_grid(kGrid, "g.yaml"));
  for (const auto& it : m.items) EXPECT_EQ(recompute_item_id(it), it.id);
  const std::string dir = ::testing::TempDir() + "/usc_manifest_rt";
  write_manifest(m, dir);
  const SweepManifest r = read_manifest(dir);
  ASSERT_EQ(r.items.size(), m.items.size());
  for (size_t i = 0; i < m.items.size(); ++i) EXPECT_EQ(item_to_json(r.items[i]), item_to_json(m.items[i]));
  EXPECT_THROW(read_manifest(dir + "/nope"), UscError);
}

// Every shipped grid (configs/grids/ and the grids behind docs/results/) plans, so none rots.
TEST(SweepPlan, ShippedGridFilesPlan) {
  int n = 0;
  for (const char* dir : {"/configs/grids", "/docs/results"})
    for (const auto& e : std::filesystem::directory_iterator(std::string(USC_SOURCE_DIR) + dir)) {
      if (e.path().extension() != ".yaml") continue;
      const SweepManifest m = plan_sweep(load_grid(e.path().string()));
      EXPECT_GT(m.items.size(), 0u) << e.path();
      ++n;
    }
  EXPECT_GE(n, 5);
}

}  // namespace
}  // namespace usc
