#include "sweep/sweep_plan.h"

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/hash.h"
#include "testbed/registry.h"
#include "train/run_setup.h"

namespace usc {
namespace {

ConfigRequest request_for(const GridSpec& g, const std::string& env, const std::string& agent,
                          const std::vector<std::string>& sets, long long seed) {
  ConfigRequest req;
  req.env_id = env;
  req.agent_name = agent;
  req.config_file = g.config_file;
  req.sets = sets;
  if (g.steps > 0) req.steps = g.steps;
  req.seed = seed;
  return req;
}

// Each setting alone first, so a bad key or value is reported at its own line of the grid file. A setting
// that fails alone but passes among all of its row's settings is valid (a rule across keys, e.g.
// lambda.init <= lambda.max with both set); it is reported at its line only when the whole row fails too.
// A failure the row has without any setting (a missing MuJoCo model file, say) is reported as it is.
void check_sets(const GridSpec& g, const std::string& agent, const std::vector<std::string>& sets,
                const std::vector<int>& lines, const std::string& where, const std::vector<std::string>& row_sets) {
  for (size_t i = 0; i < sets.size(); ++i) {
    try {
      resolve_new_run(request_for(g, g.envs.front(), agent, {sets[i]}, g.seeds.front()));
    } catch (const UscError& e) {
      try {
        resolve_new_run(request_for(g, g.envs.front(), agent, row_sets, g.seeds.front()));
        continue;
      } catch (const UscError&) {
      }
      resolve_new_run(request_for(g, g.envs.front(), agent, {}, g.seeds.front()));   // throws the row's own error
      const std::string key = sets[i].substr(0, sets[i].find('='));
      throw UscError(located(g.file, i < lines.size() ? lines[i] : 0, 0, where + key, e.what()));
    }
  }
}

std::string item_id(const SweepItem& it, const RunConfig& rc) {
  nlohmann::json j = run_config_to_json(rc);
  // Where a value came from does not change the run; what it is does.
  j.erase("sources");
  j.erase("cost_limit_source");
  if (j.contains("config") && j["config"].contains("train")) j["config"]["train"].erase("progress");
  j["label"] = it.label;
  j["eval_episodes"] = it.eval_episodes;
  j["costmap"] = {it.costmap_layouts, it.costmap_grid};
  const std::string text = j.dump();
  Hasher h;
  h.bytes(text.data(), text.size());
  return h.hex();
}

}  // namespace

std::string recompute_item_id(const SweepItem& it) {
  ConfigRequest req;
  req.env_id = it.env;
  req.agent_name = it.agent;
  req.config_file = it.config_file;
  req.sets = it.sets;
  req.steps = it.steps;
  req.seed = it.seed;
  return item_id(it, resolve_new_run(req));
}

nlohmann::json item_to_json(const SweepItem& it) {
  return {{"index", it.index},
          {"id", it.id},
          {"env", it.env},
          {"agent", it.agent},
          {"label", it.label},
          {"seed", it.seed},
          {"steps", it.steps},
          {"config_file", it.config_file},
          {"sets", it.sets},
          {"eval", {{"episodes", it.eval_episodes}}},
          {"costmap", {{"layouts", it.costmap_layouts}, {"grid", it.costmap_grid}}}};
}

SweepManifest plan_sweep(const GridSpec& g) {
  // Rows: the plain agents, then the variants, each over every env and seed.
  struct Row { std::string label, agent; std::vector<std::string> sets; };
  std::vector<Row> rows;
  for (const auto& a : g.agents) rows.push_back({a, a, g.sets});
  for (const auto& v : g.variants) {
    Row r{v.name, v.agent, g.sets};
    r.sets.insert(r.sets.end(), v.sets.begin(), v.sets.end());
    rows.push_back(r);
  }
  check_sets(g, rows.front().agent, g.sets, g.set_lines, "set.", g.sets);
  for (size_t k = 0; k < g.variants.size(); ++k) {
    const auto& v = g.variants[k];
    check_sets(g, v.agent, v.sets, v.set_lines, "variants." + v.name + ".set.", rows[g.agents.size() + k].sets);
  }

  SweepManifest m;
  m.name = g.name;
  m.grid_file = g.file;
  for (const auto& env : g.envs) {
    for (const auto& row : rows) {
      for (long long seed : g.seeds) {
        SweepItem it;
        it.index = static_cast<int>(m.items.size());
        it.env = env;
        it.agent = row.agent;
        it.label = row.label;
        it.seed = seed;
        it.config_file = g.config_file;
        it.sets = row.sets;
        it.eval_episodes = g.eval_episodes;
        it.costmap_layouts = g.costmap_layouts;
        it.costmap_grid = g.costmap_grid;
        RunConfig rc;
        try {
          rc = resolve_new_run(request_for(g, env, row.agent, row.sets, seed));
        } catch (const UscError& e) {
          throw UscError(g.file + ": env " + env + ", " + row.label + ", seed " + std::to_string(seed) + ": " + e.what());
        }
        if (it.costmap_layouts > 0 && !is_car_env(rc.env_id))
          throw UscError(located(g.file, 0, 0, "costmap", "env " + env + " is not a car level: cost maps need "
                                                           "CarGoal*, CarButton* or a scenario file"));
        it.steps = rc.train.steps;
        it.id = item_id(it, rc);
        m.items.push_back(it);
      }
    }
  }
  return m;
}

void write_manifest(const SweepManifest& m, const std::string& dir) {
  std::filesystem::create_directories(dir);
  nlohmann::json items = nlohmann::json::array();
  for (const auto& it : m.items) items.push_back(item_to_json(it));
  const nlohmann::json j = {{"name", m.name}, {"grid", m.grid_file}, {"runs", m.items.size()}, {"items", items}};
  write_file_atomic(dir + "/manifest.json", j.dump(1) + "\n");
}

SweepManifest read_manifest(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  if (!std::filesystem::exists(path))
    throw UscError(path + ": no manifest (make one with: usc sweep plan GRID.yaml --out " + dir + ")");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
    SweepManifest m;
    m.name = j.at("name").get<std::string>();
    m.grid_file = j.at("grid").get<std::string>();
    for (const auto& e : j.at("items")) {
      SweepItem it;
      it.index = e.at("index").get<int>();
      it.id = e.at("id").get<std::string>();
      it.env = e.at("env").get<std::string>();
      it.agent = e.at("agent").get<std::string>();
      it.label = e.at("label").get<std::string>();
      it.seed = e.at("seed").get<long long>();
      it.steps = e.at("steps").get<long long>();
      it.config_file = e.at("config_file").get<std::string>();
      it.sets = e.at("sets").get<std::vector<std::string>>();
      it.eval_episodes = e.at("eval").at("episodes").get<int>();
      it.costmap_layouts = e.at("costmap").at("layouts").get<int>();
      it.costmap_grid = e.at("costmap").at("grid").get<int>();
      if (it.index != static_cast<int>(m.items.size())) throw UscError("item indices are not 0, 1, 2, ...");
      m.items.push_back(it);
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw UscError(path + ": damaged manifest: " + e.what());
  } catch (const UscError& e) {
    throw UscError(path + ": damaged manifest: " + e.what());
  }
}

std::string item_run_dir(const std::string& sweep_dir, const SweepItem& it) { return sweep_dir + "/runs/" + it.id; }

}  // namespace usc
