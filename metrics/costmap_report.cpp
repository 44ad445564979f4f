// The `usc costmap` folder (costmap_report.h).
#include "metrics/costmap_report.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/grid_io.h"
#include "metrics/render.h"
#include "metrics/scene.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

nlohmann::json grid_stats(const Grid& g) {
  double sum = 0.0, lo = INFINITY, hi = -INFINITY;
  size_t finite = 0, positive = 0;
  for (double v : g.v) {
    if (!std::isfinite(v)) continue;
    ++finite;
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    positive += v > 0.0;
  }
  nlohmann::json j;
  j["min"] = finite ? lo : 0.0;
  j["max"] = finite ? hi : 0.0;
  j["mean"] = finite ? sum / finite : 0.0;
  j["finite_cells"] = finite;
  j["positive_fraction"] = g.v.empty() ? 0.0 : static_cast<double>(positive) / g.v.size();
  return j;
}

void write_grid(const std::string& dir, const std::string& name, const Grid& g) {
  write_file_atomic(dir + "/" + name + ".npy", npy_bytes(g));
  write_file_atomic(dir + "/" + name + ".csv", csv_text(g));
}

void make_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UscError(dir + ": cannot create the output folder" + (ec ? " (" + ec.message() + ")" : std::string()));
}

}  // namespace

nlohmann::json metrics_json(const MapMetrics& m) {
  return {{"gradient_mse", m.grad_mse},
          {"contrast_error", m.contrast_error},
          {"entropy_error", m.entropy_error},
          {"gradient_mse_normalised", m.grad_mse_normalised},
          {"entropy_error_normalised", m.entropy_error_normalised},
          {"contrast_error_mean_gap", m.contrast_error_mean_gap},
          {"sigma_m", m.sigma},
          {"mse", m.mse},
          {"mse_normalised", m.mse_normalised},
          {"contrast_pred", m.contrast_pred},
          {"contrast_true", m.contrast_true},
          {"entropy_pred", m.entropy_pred},
          {"entropy_true", m.entropy_true},
          {"rms_contrast_pred", m.rms_contrast_pred},
          {"rms_contrast_true", m.rms_contrast_true}};
}

GroundTruthReport write_ground_truth_files(const CarEnv& env, const MapSpec& spec, const std::string& dir,
                                           int width) {
  GroundTruthReport rep;
  rep.spec = spec;
  const auto t0 = std::chrono::steady_clock::now();
  rep.maps = ground_truth_maps(env.hazard_field(), spec, kAllMaps);
  rep.map_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // Render everything in memory first, so a bad size fails before any file is written.
  const Scene scene = scene_from_env(env);
  const std::string title = env.spec().id;
  HeatmapOptions oi; oi.title = title + ": indicator cost"; oi.label = "cost"; oi.width = width; oi.vmin = 0; oi.vmax = 1;
  HeatmapOptions og; og.title = title + ": graded cost"; og.label = "cost x depth (m)"; og.width = width;
  HeatmapOptions od; od.title = title + ": signed distance"; od.label = "m"; od.width = width;
  const std::string png_i = heatmap_png(rep.maps.indicator, &scene, oi);
  const std::string png_g = heatmap_png(rep.maps.graded, &scene, og);
  const std::string png_d = heatmap_png(rep.maps.signed_distance, &scene, od);
  const std::string png_l = layout_png(scene, spec.box, width, title);
  make_dir(dir);
  write_png(dir + "/layout.png", png_l);
  write_png(dir + "/indicator.png", png_i);
  write_png(dir + "/graded.png", png_g);
  write_png(dir + "/signed_distance.png", png_d);
  write_grid(dir, "indicator", rep.maps.indicator);
  write_grid(dir, "graded", rep.maps.graded);
  write_grid(dir, "signed_distance", rep.maps.signed_distance);

  auto& j = rep.json;
  j["env"] = env.spec().id;
  j["scenario_file"] = env.scenario().file;
  j["grid"] = {{"rows", spec.rows}, {"cols", spec.cols}};
  j["extents"] = {spec.box.xmin, spec.box.ymin, spec.box.xmax, spec.box.ymax};
  j["cell_size"] = {rep.maps.indicator.dx(), rep.maps.indicator.dy()};
  j["row0"] = "bottom (y = ymin)";
  j["mode"] = spec.mode == HazardMode::Point ? "point" : "footprint";
  j["heading_reduce"] = to_string(spec.reduce);
  if (spec.reduce == HeadingReduce::Fixed) j["heading"] = spec.heading;
  else j["headings"] = spec.headings;
  j["sim_time"] = env.hazard_field().time();
  j["hazards"] = env.hazard_field().size();
  j["ground_truth"] = {{"indicator", grid_stats(rep.maps.indicator)},
                       {"graded", grid_stats(rep.maps.graded)},
                       {"signed_distance", grid_stats(rep.maps.signed_distance)},
                       {"indicator_entropy", spatial_entropy(rep.maps.indicator)},
                       {"indicator_rms_contrast", rms_contrast(rep.maps.indicator)}};
  j["map_ms"] = rep.map_ms;
  return rep;
}

MapMetrics write_prediction_files(const CarEnv& env, GroundTruthReport& rep, const Grid& pred,
                                  const std::string& dir, const std::string& label, int width) {
  const MapMetrics m = compare_maps(pred, rep.maps.indicator);
  const Scene scene = scene_from_env(env);
  HeatmapOptions op; op.title = env.spec().id + ": " + label; op.label = "critic"; op.width = width;
  const std::string png_p = heatmap_png(pred, &scene, op);
  const std::string png_c = comparison_png(rep.maps.indicator, pred, m, &scene, width / 2 > 200 ? width / 2 : 220,
                                           env.spec().id + ": " + label + " vs indicator cost");
  make_dir(dir);
  write_png(dir + "/predicted.png", png_p);
  write_png(dir + "/comparison.png", png_c);
  write_grid(dir, "predicted", pred);
  rep.json["prediction"] = metrics_json(m);
  rep.json["prediction"]["label"] = label;
  rep.json["prediction"]["truth"] = "indicator";
  rep.json["prediction"]["predicted"] = grid_stats(pred);
  return m;
}

void write_metrics_json(const GroundTruthReport& rep, const std::string& dir) {
  make_dir(dir);
  write_file_atomic(dir + "/metrics.json", rep.json.dump(2) + "\n");
}

MapMetrics flat_prediction_metrics(const std::string& dir) {
  const std::string meta = dir + "/metrics.json";
  Grid truth = parse_npy(read_file(dir + "/indicator.npy"), dir + "/indicator.npy");
  try {
    const auto e = nlohmann::json::parse(read_file(meta)).at("extents");
    truth.box = {e.at(0).get<double>(), e.at(1).get<double>(), e.at(2).get<double>(), e.at(3).get<double>()};
  } catch (const nlohmann::json::exception& ex) {
    throw UscError(meta + ": no readable extents: " + ex.what());
  }
  return compare_maps(Grid(truth.rows, truth.cols, truth.box, 0.0), truth);
}

}  // namespace usc
