// Tests add_item_costmaps (sweep/sweep_item.h, `usc sweep costmaps`): Table 2's maps for a finished item
// planned without them are the maps its plan would have made, added once, and collected like them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/error.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_grid.h"
#include "sweep/sweep_item.h"
#include "sweep/sweep_plan.h"
#include "tests/sweep/fresh_dir.h"

namespace usc {
namespace {

namespace fs = std::filesystem;

// A tiny CarGoal1 run, with or without a costmap: block (the block changes the id, not the training).
SweepManifest tiny(const std::string& costmap) {
  return plan_sweep(parse_grid("name: t\nenvs: [CarGoal1]\nagents: [sc]\nseeds: [3]\nsteps: 300\n"
                               "set: {agent.actor_hidden: [8, 8], agent.critic_hidden: [8, 8], agent.batch: 16,\n"
                               "      agent.warmup_steps: 60, agent.update_after: 60, train.eval_every: 0,\n"
                               "      train.checkpoint_every: 300, train.log_every: 100}\n"
                               "eval: {episodes: 1}\n" + costmap,
                               "g.yaml"));
}

TEST(SweepCostmaps, MapsAddedAfterTheRunEqualThoseItsPlanWouldHaveMade) {
  const std::string d = fresh_sweep_dir("costmaps", "added"), e = fresh_sweep_dir("costmaps", "planned");
  const SweepManifest without = tiny(""), with = tiny("costmap: {layouts: 2, grid: 24}\n");
  ASSERT_NE(without.items[0].id, with.items[0].id);
  write_manifest(without, d);
  write_manifest(with, e);
  EXPECT_FALSE(add_item_costmaps(d, without.items[0], 2, 24).has_value()) << "no result yet";
  ASSERT_EQ(run_sweep_item(d, without.items[0], "none"), ItemOutcome::Completed);
  ASSERT_EQ(run_sweep_item(e, with.items[0], "none"), ItemOutcome::Completed);
  const auto added = add_item_costmaps(d, without.items[0], 2, 24);
  ASSERT_TRUE(added.has_value());
  EXPECT_FALSE(add_item_costmaps(d, without.items[0], 2, 24).has_value()) << "maps are added once";
  const CsvTable a = read_csv(collect_sweep(d, without).csv), b = read_csv(collect_sweep(e, with).csv);
  ASSERT_EQ(a.rows.size(), 1u);
  ASSERT_EQ(b.rows.size(), 1u);
  for (const char* col : {"gradient_mse", "contrast_error", "entropy_error", "layouts", "flat_gradient_mse",
                          "flat_entropy_error", "return_mean"})
    EXPECT_EQ(a.rows[0][a.column(col)], b.rows[0][b.column(col)]) << col;
  EXPECT_FALSE(a.rows[0][a.column("gradient_mse")].empty());
  const auto r = nlohmann::json::parse(read_file(item_paths(d, without.items[0]).result));
  EXPECT_TRUE(r.value("costmap_added", false));
  EXPECT_EQ(r.at("costmap"), *added) << "what it returns is what it wrote";
  EXPECT_THROW(add_item_costmaps(d, without.items[0], 0, 24), UscError);
  fs::remove_all(d);
  fs::remove_all(e);
}

}  // namespace
}  // namespace usc
