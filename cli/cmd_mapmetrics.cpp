// `usc mapmetrics --truth A.npy --pred B.npy`: the Table 2 metrics between any two maps (docs/cost_maps.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/costmap_report.h"
#include "metrics/grid_io.h"
#include "metrics/map_metrics.h"

namespace {
struct MapMetricsOpts {
  std::string truth, pred;
  double cell = 0.0, sigma = usc::kDefaultMetricSigma;
  bool json = false;
};

// The cell size of a map written by `usc costmap`: metrics.json beside it records it.
double cell_from_neighbour(const std::string& npy) {
  const std::string meta = (std::filesystem::path(npy).parent_path() / "metrics.json").string();
  if (!std::filesystem::exists(meta)) return 0.0;
  try {
    const nlohmann::json j = nlohmann::json::parse(usc::read_file(meta));
    return j.at("cell_size").at(0).get<double>();
  } catch (const std::exception&) {
    return 0.0;
  }
}

usc::cli::Registrar reg(46, [](CLI::App& app) {
  auto o = std::make_shared<MapMetricsOpts>();
  auto* c = app.add_subcommand("mapmetrics", "Gradient MSE, Contrast Error and Entropy Error between two .npy maps");
  c->add_option("--truth", o->truth, "Ground-truth map (.npy, float64, rows bottom-first)")->required();
  c->add_option("--pred", o->pred, "Predicted map (.npy, same shape)")->required();
  c->add_option("--cell", o->cell, "Cell size in metres (default: from metrics.json beside --truth, as usc costmap writes)");
  c->add_option("--sigma", o->sigma, "Gaussian smoothing of Gradient MSE in metres (default 0.1; 0 = none)");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    if (o->cell == 0.0) o->cell = cell_from_neighbour(o->truth);
    if (!(o->cell > 0.0))
      throw usc::UscError("--cell: give the cell size in metres (no metrics.json beside " + o->truth + " records it)");
    if (!(o->sigma >= 0.0)) throw usc::UscError("--sigma: must be >= 0 metres");
    usc::Grid t = usc::parse_npy(usc::read_file(o->truth), o->truth);
    usc::Grid p = usc::parse_npy(usc::read_file(o->pred), o->pred);
    if (!t.same_shape(p))
      throw usc::UscError("--pred: " + o->pred + " is " + std::to_string(p.rows) + "x" + std::to_string(p.cols) +
                          ", the truth is " + std::to_string(t.rows) + "x" + std::to_string(t.cols));
    for (usc::Grid* g : {&t, &p}) g->box = usc::Extents{0, 0, g->cols * o->cell, g->rows * o->cell};
    usc::MetricOptions mo;
    mo.sigma = o->sigma;
    const usc::MapMetrics m = usc::compare_maps(p, t, mo);
    std::printf("Gradient MSE %.4f   Contrast Error %.4f   Entropy Error %.4f   (%dx%d cells of %g m, sigma %g m)\n",
                m.grad_mse, m.contrast_error, m.entropy_error, t.rows, t.cols, o->cell, o->sigma);
    if (o->json) {
      nlohmann::json j = usc::metrics_json(m);
      j["cell_m"] = o->cell;
      j["rows"] = t.rows;
      j["cols"] = t.cols;
      std::printf("%s\n", j.dump().c_str());
    }
  });
});
}  // namespace
