// Tests report/plot_curves.{h,cpp}: which runs `usc plot --runs` averages into one curve, and the sweep item's label
// it groups by (sweep/sweep_item.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "report/plot_curves.h"
#include "sweep/sweep_item.h"

namespace usc {
namespace {

RunCurves curves(const std::string& env, const std::string& agent, const std::string& label, double y) {
  RunCurves r;
  r.env = env;
  r.agent = agent;
  r.label = label;
  r.ret = {{10, 20}, {y, y + 1}};
  r.cost = r.ret;
  return r;
}

TEST(PlotCurves, RunsOfOneRowAreAveragedAndVariantsOfOneAgentStayApart) {
  // Two seeds of the row "sc-g99", one of "sc" (a run outside a sweep: no label, so its agent), all agent sc.
  const std::vector<RunCurves> runs = {curves("CarGoal1", "sc", "sc-g99", 2), curves("CarGoal1", "sc", "", 10),
                                       curves("CarGoal1", "sc", "sc-g99", 4)};
  const auto b = band_curves(runs, false, 1);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].label, "sc-g99");
  EXPECT_EQ(b[0].row, "sc-g99");
  EXPECT_EQ(b[0].runs, 2);
  EXPECT_DOUBLE_EQ(b[0].mean[0], 3.0);
  EXPECT_DOUBLE_EQ(b[0].std[0], 1.0);   // population std over the seeds: the band's half width
  EXPECT_EQ(b[1].label, "sc");
  EXPECT_EQ(b[1].row, "sc") << "no label: the agent is the row";
  EXPECT_EQ(b[1].runs, 1);
  EXPECT_DOUBLE_EQ(b[1].mean[1], 11.0);
  // Two envs: the env joins the label.
  const auto two = band_curves({curves("CarGoal1", "sc", "sc", 1), curves("CarGoal2", "sc", "sc", 1)}, true, 1);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].label, "sc (CarGoal2)");
  EXPECT_EQ(two[1].row, "sc");
}

TEST(SweepItem, LabelOfARunComesFromTheItemsResultBesideIt) {
  namespace fs = std::filesystem;
  const fs::path item = fs::path(::testing::TempDir()) / "usc_plot_item";
  fs::remove_all(item);
  fs::create_directories(item / "run");
  EXPECT_EQ(item_label_of_run((item / "run").string()), "") << "no result.json: not a sweep item";
  write_file_atomic((item / "result.json").string(), R"({"label": "sc-adam-2e-3-500k", "agent": "sc"})");
  EXPECT_EQ(item_label_of_run((item / "run").string()), "sc-adam-2e-3-500k");
  EXPECT_EQ(item_label_of_run((item / "run").string() + "/"), "sc-adam-2e-3-500k") << "a trailing slash";
  fs::create_directories(item / "other");
  EXPECT_EQ(item_label_of_run((item / "other").string()), "") << "only the item's run folder is its run";
  write_file_atomic((item / "result.json").string(), "{not json");
  EXPECT_EQ(item_label_of_run((item / "run").string()), "") << "an unreadable result is no label, not an error";
  fs::remove_all(item);
}

}  // namespace
}  // namespace usc
