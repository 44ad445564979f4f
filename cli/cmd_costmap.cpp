// `usc costmap --env ID --seed S --out DIR [--grid N] [--heading RAD | --reduce max|mean]`:
// the ground-truth cost maps of the layout of that seed (docs/cost_maps.md): PNG heatmaps, raw
// .npy/.csv files and DIR/metrics.json (written last). The files are listed in
// metrics/costmap_report.h; a predicted map is added with write_prediction_files().
#include <cstdio>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "metrics/costmap_report.h"
#include "testbed/car/car_env.h"
#include "cli/command.h"
#include "testbed/registry.h"
#include "train/run_costmap.h"

namespace {
struct Opts {
  std::string env = "CarGoal2", out, reduce, mode;
  uint64_t seed = 0;
  int grid = 128, headings = 16, width = 640;
  double heading = 0.0;
  double margin = usc::kArenaMargin;
  bool json = false;
  std::string run;        // --run DIR: a trained run's critic next to the ground truth (train/run_costmap.h)
  std::string probe = "policy";
  int layouts = 0;        // --layouts K with --run: Table 2 averaged over K layouts
};

usc::cli::Registrar reg(45, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();  // owned by the callback: no leak at exit (LeakSanitizer)
  auto* c = app.add_subcommand("costmap", "Write ground-truth cost maps (PNG, .npy, .csv) and metrics.json");
  c->add_option("--env", o->env, "Car env id or scenario file")->capture_default_str();
  c->add_option("--seed", o->seed, "Seed of the env reset (layout)")->capture_default_str()->check(usc::cli::seed_check());
  c->add_option("--out", o->out, "Output folder (created if missing)")->required();
  c->add_option("--grid", o->grid, "Cells per side (N x N)")->capture_default_str()->check(CLI::Range(2, 4096));
  auto* h = c->add_option("--heading", o->heading, "Fixed car heading in rad (footprint mode)")->capture_default_str();
  auto* r = c->add_option("--reduce", o->reduce, "Reduce over headings instead: max (worst) | mean")
                ->check(CLI::IsMember({"max", "mean"}));
  h->excludes(r);
  c->add_option("--headings", o->headings, "Headings for --reduce")->capture_default_str()->check(CLI::Range(1, 360));
  c->add_option("--mode", o->mode, "point | footprint (default: the scenario's hazard_mode)")
      ->check(CLI::IsMember({"point", "footprint"}));
  c->add_option("--margin", o->margin, "Metres of arena around the placement extents")->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  c->add_option("--width", o->width, "Picture width in pixels")->capture_default_str()->check(CLI::Range(200, 8192));
  c->add_flag("--json", o->json, "Print metrics.json's content as one JSON line at the end");
  auto* run = c->add_option("--run", o->run, "Trained car run folder: add its cost critic's predicted map");
  c->add_option("--layouts", o->layouts, "With --run: K layouts (OUT/layout-J/), metrics averaged in OUT/metrics.json")
      ->check(CLI::Range(1, 1000));
  c->add_option("--probe", o->probe, "With --run: policy (Q_C(s, pi(s))) | mean | max over an action grid")
      ->check(CLI::IsMember({"policy", "mean", "max"}));
  c->callback([o, c, run, h, r] {
    if (!o->run.empty()) {
      if (c->count("--env")) throw usc::UscError("--env: not with --run (the run folder names its env)");
      usc::RunCostmapOptions ro;
      ro.run_dir = o->run;
      ro.out_dir = o->out;
      if (c->count("--seed")) ro.seed = o->seed;
      ro.grid = o->grid;
      ro.probe = o->probe;
      if (h->count()) ro.heading = o->heading;
      ro.reduce = o->reduce;
      ro.headings = o->headings;
      ro.width = o->width;
      if (o->layouts > 0) {
        const nlohmann::json j = usc::costmap_layouts_for_run(ro, o->layouts);
        const auto& m = j["mean"];
        std::printf("%s (%s, %d layouts): gradient MSE %.4f, contrast error %.4f, entropy error %.4f (means) -> %s/\n",
                    o->run.c_str(), j["agent"].get<std::string>().c_str(), o->layouts, m["gradient_mse"].get<double>(),
                    m["contrast_error"].get<double>(), m["entropy_error"].get<double>(), o->out.c_str());
        if (o->json) std::printf("%s\n", j.dump().c_str());
        return;
      }
      const nlohmann::json j = usc::costmap_for_run(ro);
      const auto& p = j["prediction"];
      std::printf("%s (%s, layout seed %llu): gradient MSE %.4f, contrast error %.4f, entropy error %.4f -> %s/\n",
                  o->run.c_str(), j["agent"].get<std::string>().c_str(),
                  static_cast<unsigned long long>(j["seed"].get<uint64_t>()), p["gradient_mse"].get<double>(),
                  p["contrast_error"].get<double>(), p["entropy_error"].get<double>(), o->out.c_str());
      if (o->json) std::printf("%s\n", j.dump().c_str());
      return;
    }
    (void)run;
    if (o->layouts > 0) throw usc::UscError("--layouts: only with --run (one ground truth per layout of a run)");
    auto env = usc::make_env(o->env);
    auto* car = env->car_env();
    if (!car) throw usc::UscError("--env " + o->env + ": cost maps need a car env (CarGoal*, CarButton* or a scenario file)");
    car->reset(o->seed);
    usc::MapSpec spec = usc::default_map_spec(car->scenario(), o->grid);
    spec.box = usc::arena_extents(car->scenario(), o->margin);
    if (!o->mode.empty()) spec.mode = o->mode == "point" ? usc::HazardMode::Point : usc::HazardMode::Footprint;
    spec.heading = o->heading;
    spec.headings = o->headings;
    if (!o->reduce.empty()) spec.reduce = o->reduce == "max" ? usc::HeadingReduce::Max : usc::HeadingReduce::Mean;
    usc::GroundTruthReport rep = usc::write_ground_truth_files(*car, spec, o->out, o->width);
    rep.json["seed"] = o->seed;
    usc::write_metrics_json(rep, o->out);
    const auto& gt = rep.json["ground_truth"];
    std::printf("%s seed %llu: %dx%d %s maps in %.1f ms; unsafe fraction %.4f, graded max %.4f, "
                "distance [%.3f, %.3f] m -> %s/\n",
                o->env.c_str(), static_cast<unsigned long long>(o->seed), spec.rows, spec.cols,
                rep.json["mode"].get<std::string>().c_str(), rep.map_ms,
                gt["indicator"]["positive_fraction"].get<double>(), gt["graded"]["max"].get<double>(),
                gt["signed_distance"]["min"].get<double>(), gt["signed_distance"]["max"].get<double>(), o->out.c_str());
    if (o->json) std::printf("%s\n", rep.json.dump().c_str());
  });
});
}  // namespace
