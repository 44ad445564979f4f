// Tests `usc mapmetrics` (any two .npy maps) and `usc costmap --run --layouts K` end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "metrics/grid_io.h"
#include "tests/reliability/usc_process.h"

namespace usc::reltest {
namespace {

nlohmann::json last_json(const ProcResult& r) { return nlohmann::json::parse(r.last_out_line()); }

TEST(MapCommands, MapMetricsBetweenTwoNpyFiles) {
  const std::string d = scratch_dir("mapmetrics");
  ASSERT_EQ(run_usc({"costmap", "--env", "CarGoal2", "--seed", "0", "--grid", "64", "--out", d + "/gt"}, d).code, 0);
  const std::string truth = d + "/gt/indicator.npy";
  const Grid t = parse_npy(read_file(truth), truth);
  double f = 0.0;
  for (double v : t.v) f += v / static_cast<double>(t.v.size());
  Grid flat = t;
  for (double& v : flat.v) v = 0.25;
  write_file_atomic(d + "/flat.npy", npy_bytes(flat));

  // The cell size comes from metrics.json beside the truth; identical maps score 0.
  auto r = run_usc({"mapmetrics", "--truth", truth, "--pred", truth, "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(last_json(r)["gradient_mse"], 0.0);
  EXPECT_EQ(last_json(r)["entropy_error"], 0.0);
  const nlohmann::json meta = nlohmann::json::parse(read_file(d + "/gt/metrics.json"));
  EXPECT_EQ(last_json(r)["cell_m"], meta["cell_size"][0]);
  // Flat against the indicator: Entropy Error ln(1/f), Contrast Error sqrt(f (1 - f)), GradMSE O(1).
  r = run_usc({"mapmetrics", "--truth", truth, "--pred", d + "/flat.npy", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(last_json(r)["entropy_error"].get<double>(), std::log(1.0 / f), 1e-9);
  EXPECT_NEAR(last_json(r)["contrast_error"].get<double>(), std::sqrt(f * (1 - f)), 1e-6);
  EXPECT_GT(last_json(r)["gradient_mse"].get<double>(), 0.5);
  EXPECT_LT(last_json(r)["gradient_mse"].get<double>(), 3.0);
  // --sigma 0 and a coarser --cell change Gradient MSE only.
  r = run_usc({"mapmetrics", "--truth", truth, "--pred", d + "/flat.npy", "--cell", "0.1", "--sigma", "0", "--json"}, d);
  const double g = last_json(r)["gradient_mse"].get<double>();
  EXPECT_NEAR(g, last_json(r)["gradient_mse_normalised"].get<double>() / (0.1 * 0.1), 1e-9 * g);

  // Errors: no cell size known, a shape mismatch, a file that is not .npy.
  r = run_usc({"mapmetrics", "--truth", d + "/flat.npy", "--pred", truth}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--cell: give the cell size in metres"), std::string::npos) << r.err;
  Grid small(8, 8, t.box, 0.0);
  write_file_atomic(d + "/small.npy", npy_bytes(small));
  r = run_usc({"mapmetrics", "--truth", truth, "--pred", d + "/small.npy"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is 8x8, the truth is 64x64"), std::string::npos) << r.err;
  r = run_usc({"mapmetrics", "--truth", truth, "--pred", d + "/gt/metrics.json"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("metrics.json"), std::string::npos) << r.err;
}

TEST(MapCommands, CostmapOfARunOverSeveralLayouts) {
  const std::string d = scratch_dir("costmap_layouts");
  const auto train = run_usc(std::vector<std::string>{"train", "--env", "CarGoal1", "--agent", "sc", "--steps", "200",
                                                      "--out", d + "/run"} + small_run_args(), d);
  ASSERT_EQ(train.code, 0) << train.err;
  const auto r = run_usc({"costmap", "--run", d + "/run", "--layouts", "2", "--grid", "16", "--out", d + "/maps", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(d + "/maps/metrics.json"));
  EXPECT_EQ(j, last_json(r));
  ASSERT_EQ(j["layouts"].size(), 2u);
  EXPECT_NE(j["layouts"][0]["seed"], j["layouts"][1]["seed"]) << "two different layouts";
  for (const char* k : {"gradient_mse", "contrast_error", "entropy_error"}) {
    const double a = j["layouts"][0][k], b = j["layouts"][1][k];
    EXPECT_DOUBLE_EQ(j["mean"][k].get<double>(), a / 2 + b / 2) << k;
    EXPECT_NEAR(j["std"][k].get<double>(), std::abs(a - b) / std::sqrt(2.0), 1e-12) << k;
    // Each layout's own folder holds its maps and metrics.
    const nlohmann::json lj = nlohmann::json::parse(read_file(d + "/maps/layout-1/metrics.json"));
    EXPECT_EQ(lj["prediction"][k], j["layouts"][1][k]);
  }
  EXPECT_TRUE(std::filesystem::exists(d + "/maps/layout-0/predicted.npy"));
  const auto bad = run_usc({"costmap", "--env", "CarGoal1", "--layouts", "2", "--out", d + "/x"}, d);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--layouts: only with --run"), std::string::npos);
}

}  // namespace
}  // namespace usc::reltest
