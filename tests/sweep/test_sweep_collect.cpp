// Tests sweep/sweep_collect.{h,cpp}: results.csv from the finished items, and rows kept from an earlier
// results.csv for items whose run folder is gone (matched by id, checked against the manifest).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/error.h"
#include "metrics/grid_io.h"
#include "metrics/map_metrics.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_grid.h"
#include "sweep/sweep_item.h"
#include "sweep/sweep_plan.h"
#include "tests/sweep/fresh_dir.h"

namespace usc {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) { return fresh_sweep_dir("collect", name); }

SweepManifest three_seeds() {
  return plan_sweep(parse_grid("name: t\nenvs: [CarGoal1]\nagents: [sc]\nseeds: [0, 1, 2]\nsteps: 5000\n", "g.yaml"));
}

void finish(const std::string& dir, const SweepItem& it, double ret) {
  const ItemPaths p = item_paths(dir, it);
  fs::create_directories(p.dir);
  std::ofstream(p.result) << R"({"cost_limit": 25, "wall_seconds": 3, "eval": {"episodes": 50, "return_mean": )" << ret
                          << R"(, "return_std": 1, "cost_mean": 4, "cost_std": 2, "length_mean": 1000, "cost_median": 3,
                                 "cost_above_limit": 0.1}})";
}

// A results.csv row for item `it` with the given return; `seed` overrides the item's seed when >= 0.
std::string row(const SweepItem& it, const std::string& ret, int seed = -1) {
  return it.id + "," + std::to_string(it.index) + "," + it.env + "," + it.agent + "," + it.label + "," +
         std::to_string(seed >= 0 ? seed : it.seed) + "," + std::to_string(it.steps) + ",25,50," + ret +
         ",1,4,2,1000,3,,,,,3,0.1,,,\n";
}

std::string header() {
  std::string h;
  for (size_t i = 0; i < results_columns().size(); ++i) h += (i ? "," : "") + results_columns()[i];
  return h + "\n";
}

TEST(SweepCollect, WritesOneRowPerFinishedItemInManifestOrder) {
  const std::string d = fresh_dir("plain");
  const SweepManifest m = three_seeds();
  write_manifest(m, d);
  finish(d, m.items[2], 7.5);
  finish(d, m.items[0], 2.5);
  const CollectReport r = collect_sweep(d, m);
  EXPECT_EQ(r.rows, 2);
  EXPECT_EQ(r.missing, 1);
  EXPECT_EQ(r.kept, 0);
  const CsvTable t = read_csv(r.csv);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.header, results_columns());
  EXPECT_EQ(t.rows[0][t.column("seed")], "0");
  EXPECT_EQ(t.rows[1][t.column("return_mean")], "7.5");
  fs::remove_all(d);
}

TEST(SweepCollect, KeptRowsStandInForLostItemsAndAFreshResultWins) {
  const std::string d = fresh_dir("keep");
  const SweepManifest m = three_seeds();
  write_manifest(m, d);
  finish(d, m.items[1], 9.0);   // landed again on the new machine
  const std::string keep = d + "/committed.csv";
  write_file_atomic(keep, header() + row(m.items[0], "1.25") + row(m.items[1], "8.0") +
                              "0123456789abcdef,7,CarGoal2,sc,sc,0,5000,25,50,1,1,4,2,1000,3,,,,,3,0.1,,,\n");
  const CollectReport r = collect_sweep(d, m, {keep});
  EXPECT_EQ(r.rows, 2);
  EXPECT_EQ(r.kept, 1) << "item 1 has its own result";
  EXPECT_EQ(r.foreign, 1) << "the row of another sweep is left out";
  EXPECT_EQ(r.missing, 1);
  const CsvTable t = read_csv(r.csv);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.column("return_mean")], "1.25") << "kept as read";
  EXPECT_EQ(t.rows[1][t.column("return_mean")], "9") << "the folder's result, not the kept row";
  fs::remove_all(d);
}

TEST(SweepCollect, AKeptRowThatDisagreesWithItsItemIsAnErrorNamingFileAndLine) {
  const std::string d = fresh_dir("bad");
  const SweepManifest m = three_seeds();
  write_manifest(m, d);
  const std::string keep = d + "/committed.csv";
  write_file_atomic(keep, header() + row(m.items[0], "1") + row(m.items[2], "2", 5));
  try {
    collect_sweep(d, m, {keep});
    FAIL() << "a kept row with another seed than its item's was accepted";
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()), keep + ":3: id " + m.items[2].id + ": seed is '5', the manifest's item has '2'");
  }
  EXPECT_FALSE(fs::exists(d + "/results.csv")) << "nothing is half-written";

  write_file_atomic(keep, header() + row(m.items[0], "1"));
  const std::string again = d + "/again.csv";
  write_file_atomic(again, header() + row(m.items[0], "1"));
  try {
    collect_sweep(d, m, {keep, again});
    FAIL() << "an id kept twice was accepted";
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()), again + ":2: id " + m.items[0].id + " appears again (first at " + keep + ":2)");
  }

  write_file_atomic(keep, "id,index,env\n" + m.items[0].id + ",0,CarGoal1\n");
  try {
    collect_sweep(d, m, {keep});
    FAIL() << "a file without the results columns was accepted";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find(keep), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("agent"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

TEST(SweepCollect, AKeptFileOfAnOlderBuildLeavesTheFlatColumnsEmpty) {
  const std::string d = fresh_dir("old");
  const SweepManifest m = three_seeds();
  write_manifest(m, d);
  std::string old_header = header();
  old_header = old_header.substr(0, old_header.find(",flat_")) + "\n";
  std::string old_row = row(m.items[0], "1.5");
  old_row = old_row.substr(0, old_row.size() - 4) + "\n";   // without the three flat cells
  const std::string keep = d + "/old.csv";
  write_file_atomic(keep, old_header + old_row);
  const CollectReport r = collect_sweep(d, m, {keep});
  EXPECT_EQ(r.kept, 1);
  const CsvTable t = read_csv(r.csv);
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.rows[0].size(), results_columns().size());
  EXPECT_EQ(t.rows[0][t.column("return_mean")], "1.5");
  EXPECT_EQ(t.rows[0][t.column("flat_gradient_mse")], "");
  fs::remove_all(d);
}

TEST(SweepCollect, AnItemWithCostMapsGetsTheFlatMapsScoresOnItsLayouts) {
  const std::string d = fresh_dir("flat");
  const SweepManifest m = three_seeds();
  write_manifest(m, d);
  const ItemPaths p = item_paths(d, m.items[0]);
  // Two hand-made layouts: an 8 x 8 truth with a 2 x 2 disc, placed differently.
  std::vector<MapMetrics> flat;
  for (int j = 0; j < 2; ++j) {
    const std::string ld = p.dir + "/costmap/layout-" + std::to_string(j);
    fs::create_directories(ld);
    Grid truth(8, 8, Extents{-1.0, -1.0, 1.0, 1.0}, 0.0);
    for (int r = 3 + j; r < 5 + j; ++r)
      for (int c = 2; c < 4 + j; ++c) truth.at(r, c) = 1.0;
    write_file_atomic(ld + "/indicator.npy", npy_bytes(truth));
    write_file_atomic(ld + "/metrics.json", R"({"extents": [-1.0, -1.0, 1.0, 1.0]})");
    flat.push_back(compare_maps(Grid(8, 8, truth.box, 0.0), truth));
  }
  std::ofstream(p.result) << R"({"cost_limit": 25, "eval": {"episodes": 5, "return_mean": 1, "return_std": 0,
      "cost_mean": 0, "cost_std": 0, "length_mean": 1000},
      "costmap": {"layouts": [{"layout": 0}, {"layout": 1}], "mean": {"gradient_mse": 0.5, "contrast_error": 0.2,
      "entropy_error": 0.1}}})";
  const CollectReport r = collect_sweep(d, m);
  const CsvTable t = read_csv(r.csv);
  ASSERT_EQ(t.rows.size(), 1u);
  double g = 0.0, c = 0.0, e = 0.0;
  ASSERT_TRUE(t.number(0, t.column("flat_gradient_mse"), g));
  ASSERT_TRUE(t.number(0, t.column("flat_contrast_error"), c));
  ASSERT_TRUE(t.number(0, t.column("flat_entropy_error"), e));
  EXPECT_DOUBLE_EQ(g, (flat[0].grad_mse + flat[1].grad_mse) / 2);
  EXPECT_DOUBLE_EQ(c, (flat[0].contrast_error + flat[1].contrast_error) / 2);
  EXPECT_NE(flat[0].entropy_error, flat[1].entropy_error) << "the layouts differ, so the mean is a mean";
  EXPECT_DOUBLE_EQ(e, (flat[0].entropy_error + flat[1].entropy_error) / 2);
  EXPECT_EQ(t.rows[0][t.column("gradient_mse")], "0.5") << "the critic's own figures are untouched";
  fs::remove(p.dir + "/costmap/layout-1/indicator.npy");
  EXPECT_THROW(collect_sweep(d, m), UscError) << "a layout folder without its truth is an error, not a silent gap";
  fs::remove_all(d);
}

}  // namespace
}  // namespace usc
