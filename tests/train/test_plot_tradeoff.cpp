// Tests train/plot_tradeoff.{h,cpp}: one point per task and agent with seed statistics, the picture.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/canvas.h"
#include "train/plot_tradeoff.h"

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

}  // namespace
}  // namespace usc
