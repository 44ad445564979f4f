#include "train/run_costmap.h"

#include <cmath>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/costmap_report.h"
#include "testbed/car/car_env.h"
#include "testbed/registry.h"
#include "train/config/run_config.h"
#include "train/critic_map.h"
#include "train/evaluate.h"
#include "train/run_setup.h"

namespace usc {

nlohmann::json costmap_for_run(const RunCostmapOptions& o) {
  const RunConfig rc = load_run_config(o.run_dir);
  if (!is_car_env(rc.env_id))
    throw InputError("run", "run " + o.run_dir + ": env " + rc.env_id + " is not a car env; cost maps need CarGoal*, "
                   "CarButton* or a scenario file");
  check_critic_probe(o.probe);
  std::string agent_file;
  auto agent = load_run_agent(o.run_dir, rc, &agent_file);
  auto env = make_env(rc.env_id);
  auto* car = env->car_env();
  if (!car) throw InputError("run", "run " + o.run_dir + ": env " + rc.env_id + " did not build a car env");
  const uint64_t seed = o.seed ? *o.seed : episode_seed(static_cast<uint64_t>(rc.train.seed), kTestEpisodes, 0);
  car->reset(seed);

  CriticMapOptions co;
  co.grid = o.grid;
  co.probe = o.probe;
  co.heading = o.heading;
  co.reduce = o.reduce;
  co.headings = o.headings;
  const MapSpec spec = critic_map_spec(car->scenario(), co);
  GroundTruthReport rep = write_ground_truth_files(*car, spec, o.out_dir, o.width);
  const Grid predicted = agent_cost_map(*car, *agent, spec, o.probe);
  write_prediction_files(*car, rep, predicted, o.out_dir, rc.agent_name + " Q_C (" + o.probe + " probe)", o.width);
  rep.json["seed"] = seed;
  rep.json["run"] = o.run_dir;
  rep.json["agent"] = rc.agent_name;
  rep.json["agent_file"] = agent_file;
  rep.json["probe"] = o.probe;
  write_metrics_json(rep, o.out_dir);
  return rep.json;
}

nlohmann::json costmap_layouts_for_run(const RunCostmapOptions& o, int layouts) {
  if (layouts < 1) throw InputError("layouts", "layouts: must be >= 1, got " + std::to_string(layouts));
  const RunConfig rc = load_run_config(o.run_dir);
  const char* keys[] = {"gradient_mse", "contrast_error", "entropy_error"};
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::vector<double>> values(3);
  for (int j = 0; j < layouts; ++j) {
    RunCostmapOptions lo = o;
    lo.out_dir = o.out_dir + "/layout-" + std::to_string(j);
    lo.seed = o.seed ? *o.seed + static_cast<uint64_t>(j)
                     : episode_seed(static_cast<uint64_t>(rc.train.seed), kTestEpisodes, static_cast<uint64_t>(j));
    const nlohmann::json m = costmap_for_run(lo);
    nlohmann::json row = {{"layout", j}, {"seed", *lo.seed}, {"dir", lo.out_dir}};
    for (int k = 0; k < 3; ++k) {
      const double v = m.at("prediction").at(keys[k]).get<double>();
      row[keys[k]] = v;
      values[k].push_back(v);
    }
    rows.push_back(row);
  }
  nlohmann::json mean, stdev;
  for (int k = 0; k < 3; ++k) {
    double mu = 0.0, ss = 0.0;
    for (double v : values[k]) mu += v / layouts;
    for (double v : values[k]) ss += (v - mu) * (v - mu);
    mean[keys[k]] = mu;
    stdev[keys[k]] = layouts > 1 ? std::sqrt(ss / (layouts - 1)) : 0.0;  // sample std over layouts
  }
  const nlohmann::json out = {{"run", o.run_dir}, {"agent", rc.agent_name}, {"env", rc.env_id},
                              {"grid", o.grid},   {"layouts", rows},       {"mean", mean}, {"std", stdev}};
  write_file_atomic(o.out_dir + "/metrics.json", out.dump(2) + "\n");
  return out;
}

}  // namespace usc
