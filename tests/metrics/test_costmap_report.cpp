// The `usc costmap` folder: every file is there, the raw files hold the maps, metrics.json parses
// and the prediction part is added by write_prediction_files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "common/atomic_file.h"
#include "metrics/costmap_report.h"
#include "common/error.h"
#include "metrics/grid_io.h"
#include "metrics/map_metrics.h"
#include "metrics/render.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("usc_costmap_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p.string();
}

TEST(CostmapReport, WritesEveryFileAndMetricsJsonLast) {
  CarEnv env(load_builtin_scenario("CarGoal2"), "CarGoal2");
  env.reset(3);
  const std::string dir = temp_dir("gt");
  MapSpec spec = default_map_spec(env.scenario(), 40);
  GroundTruthReport rep = write_ground_truth_files(env, spec, dir, 400);
  EXPECT_FALSE(std::filesystem::exists(dir + "/metrics.json"));
  // A smooth fake critic: high near hazards, from the signed distance.
  Grid pred = rep.maps.signed_distance;
  for (double& v : pred.v) v = std::exp(-4.0 * std::max(v, 0.0));
  const MapMetrics m = write_prediction_files(env, rep, pred, dir, "fake critic", 400);
  write_metrics_json(rep, dir);
  for (const char* f : {"layout.png", "indicator.png", "graded.png", "signed_distance.png", "predicted.png",
                        "comparison.png", "indicator.npy", "indicator.csv", "graded.npy", "signed_distance.npy",
                        "predicted.npy", "metrics.json"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const Grid ind = parse_npy(read_file(dir + "/indicator.npy"), "indicator.npy");
  EXPECT_EQ(ind.v, rep.maps.indicator.v);
  const auto j = nlohmann::json::parse(read_file(dir + "/metrics.json"));
  EXPECT_EQ(j["env"], "CarGoal2");
  EXPECT_EQ(j["grid"]["rows"], 40);
  EXPECT_EQ(j["hazards"], 10);
  EXPECT_GT(j["ground_truth"]["indicator"]["positive_fraction"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(j["prediction"]["gradient_mse"].get<double>(), m.grad_mse);
  EXPECT_GT(m.grad_mse, 0.0);
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(read_file(dir + "/comparison.png"), w, h));
  EXPECT_EQ(w, 3 * 220);
  if (!std::getenv("USC_KEEP_TEST_OUTPUT")) std::filesystem::remove_all(dir);
}

TEST(CostmapReport, AFlatMapScoresTheTruthsOwnContrastAndEntropyGap) {
  CarEnv env(load_builtin_scenario("CarGoal1"), "CarGoal1");
  env.reset(5);
  const std::string dir = temp_dir("flat");
  GroundTruthReport rep = write_ground_truth_files(env, default_map_spec(env.scenario(), 48), dir, 400);
  write_metrics_json(rep, dir);
  const MapMetrics f = flat_prediction_metrics(dir);
  const Grid& truth = rep.maps.indicator;
  // N(flat) = 0: its RMS contrast is 0, its entropy that of a uniform map, ln(HW), and its gradient 0.
  EXPECT_NEAR(f.contrast_error, rms_contrast(truth), 1e-12);
  EXPECT_NEAR(f.entropy_error, std::log(48.0 * 48.0) - spatial_entropy(truth), 1e-9);
  EXPECT_DOUBLE_EQ(f.grad_mse, compare_maps(Grid(48, 48, truth.box, 7.0), truth).grad_mse)
      << "any constant map scores the same";
  EXPECT_GT(f.grad_mse, 0.0);
  ASSERT_NE(truth.box.xmax, Extents{}.xmax) << "a box the default would not give";
  EXPECT_DOUBLE_EQ(f.grad_mse, compare_maps(Grid(48, 48, truth.box, 0.0), truth).grad_mse)
      << "the extents come back from metrics.json: Gradient MSE is per metre";
  std::filesystem::remove(dir + "/metrics.json");
  try {
    flat_prediction_metrics(dir);
    ADD_FAILURE() << "a folder without metrics.json was read";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/metrics.json"), std::string::npos) << e.what();
  }
  if (!std::getenv("USC_KEEP_TEST_OUTPUT")) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace usc
