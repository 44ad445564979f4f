// Tests report/plot_tradeoff.{h,cpp}: one point per task and agent with seed statistics, the picture.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/canvas.h"
#include "report/agent_colours.h"
#include "report/plot_tradeoff.h"

namespace usc {
namespace {

CsvRow row(const std::string& env, const std::string& label, double ret, double cost) {
  return {{"env", env}, {"label", label}, {"return_mean", std::to_string(ret)},
          {"cost_mean", std::to_string(cost)}, {"cost_limit", "5"}};
}

TEST(PlotTradeoff, PointsAreSeedMeansWithSampleStd) {
  const std::vector<CsvRow> rows = {row("CarGoal2", "usc", 8, 4), row("CarGoal2", "usc", 10, 6),
                                    row("CarGoal2", "ddpg", 12, 9), row("CarGoal1", "sc", 1, 0)};
  const auto pts = tradeoff_points(rows, "r.csv");
  ASSERT_EQ(pts.size(), 3u);
  // The paper's task order (CarGoal1 first) and agent order (ddpg before usc).
  EXPECT_EQ(pts[0].env, "CarGoal1");
  EXPECT_EQ(pts[1].label, "ddpg");
  EXPECT_EQ(pts[2].label, "usc");
  EXPECT_DOUBLE_EQ(pts[2].ret.mean, 9.0);
  EXPECT_DOUBLE_EQ(pts[2].cost.std, std::sqrt(2.0));
  EXPECT_EQ(pts[2].cost.n, 2);
  EXPECT_DOUBLE_EQ(pts[2].cost_limit, 5.0);
}

TEST(PlotTradeoff, WritesOnePanelPerTask) {
  const std::string png = ::testing::TempDir() + "/usc_tradeoff.png";
  std::filesystem::remove(png);
  plot_tradeoff({row("CarGoal2", "usc", 8, 4), row("CarGoal1", "sc", 1, 0)}, "r.csv", png, 300, 300);
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(read_file(png), w, h));
  EXPECT_EQ(w, 600);
  EXPECT_GT(h, 300);
  EXPECT_THROW(plot_tradeoff({}, "r.csv", png), UscError);
  EXPECT_THROW(tradeoff_points({{{"env", "CarGoal1"}, {"label", "sc"}}}, "r.csv"), UscError) << "no return column";
}

// A scenario file's panel is titled by its stem: the whole path did not fit a panel and was cut off.
TEST(PlotTradeoff, AScenarioFilesPanelIsNamedByItsStem) {
  EXPECT_EQ(tradeoff_panel_name("configs/scenarios/car_goal1_near_lidar1.yaml"), "car_goal1_near_lidar1");
  EXPECT_EQ(tradeoff_panel_name("../levels/my.level.yml"), "my.level");
  EXPECT_EQ(tradeoff_panel_name("level.yaml"), "level");
  EXPECT_EQ(tradeoff_panel_name("CarGoal1"), "CarGoal1");
  EXPECT_EQ(tradeoff_panel_name("FetchReachSafe"), "FetchReachSafe");
}

// A protocol search's many rows: the legend wraps into more rows (a taller picture, not swatches over the
// footnote) and every variant has a colour of its own.
TEST(PlotTradeoff, ManyVariantsWrapTheLegendAndKeepDistinctColours) {
  const std::string png = ::testing::TempDir() + "/usc_tradeoff_many.png";
  std::vector<CsvRow> rows = {row("CarGoal1", "ddpg", 20, 80)};
  plot_tradeoff(rows, "r.csv", png, 300, 300);
  int w = 0, h1 = 0, h2 = 0;
  ASSERT_TRUE(png_size(read_file(png), w, h1));
  std::set<std::vector<double>> seen;
  for (int i = 0; i < 8; ++i) {
    const std::string label = "sc-variant-" + std::to_string(i);
    rows.push_back(row("CarGoal1", label, i, 10.0 * i));
    const Rgb c = agent_colour(label, i);
    seen.insert({c.r, c.g, c.b});
  }
  EXPECT_EQ(seen.size(), 8u) << "eight variants, eight colours";
  for (int i = 0; i + 1 < 8; ++i) {   // neighbouring variants are told apart at a glance
    const Rgb a = agent_colour("v", i), b = agent_colour("v", i + 1);
    const double d = std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b));
    EXPECT_GT(d, 0.5) << "variants " << i << " and " << i + 1;
  }
  EXPECT_TRUE(agent_colour_is_fixed("ddpg"));
  EXPECT_FALSE(agent_colour_is_fixed("sc-variant-0"));
  plot_tradeoff(rows, "r.csv", png, 300, 300);
  ASSERT_TRUE(png_size(read_file(png), w, h2));
  EXPECT_GT(h2, h1 + 40) << "nine labels in a 300 px picture need several legend rows";
}

}  // namespace
}  // namespace usc
