#include "sweep/sweep_grid.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/scenario_file_id.h"
#include "common/text.h"
#include "common/yaml/yaml_reader.h"

namespace usc {
namespace {

using yaml::Map;
using yaml::Value;

const std::vector<std::string> kAgents = {"ddpg", "sc", "csc", "usc-nr", "usc"};
constexpr size_t kMaxGridBytes = 1 << 20;

// A relative scenario path or config file is relative to the grid file's folder; a bare id stays.
std::string resolve_path(const std::string& p, const std::string& grid_file) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  const auto dir = std::filesystem::path(grid_file).parent_path();
  return (dir / p).lexically_normal().string();
}

// `set:` blocks become "key=value" assignments; the value keeps its YAML spelling ([64, 64], 1e-3).
std::vector<std::string> parse_sets(const Value& v, std::vector<int>& lines) {
  if (!v.node().IsMap()) v.fail("expected a mapping of settings (e.g. {agent.lambda.max: 10}), got " + v.describe());
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& kv : v.node()) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const Value item = v.child(kv.second, v.path() + "." + key, kv.first.Mark());
    if (key.empty()) item.fail("setting names must be plain text");
    if (!seen.insert(key).second) item.fail("set twice");
    std::string text;
    if (kv.second.IsScalar()) {
      text = kv.second.Scalar();
    } else if (kv.second.IsSequence()) {
      YAML::Emitter e;
      e << YAML::Flow << kv.second;
      text = e.c_str();
    } else {
      item.fail("expected a value or a list, got " + item.describe());
    }
    out.push_back(key + "=" + text);
    lines.push_back(kv.first.Mark().line + 1);
  }
  return out;
}

std::vector<std::string> string_list(const Value& v, size_t max_len) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const Value& item : v.items(1, 1000)) {
    out.push_back(item.string(max_len));
    if (!seen.insert(out.back()).second) item.fail("'" + printable(out.back()) + "' is listed twice");
  }
  return out;
}

GridSpec parse_root(const Value& root, const std::string& file) {
  const Map m(root, {"name", "envs", "agents", "seeds", "steps", "config", "set", "variants", "eval", "costmap"});
  GridSpec g;
  g.file = file;
  g.name = m.has("name") ? m.get("name").string(100) : std::filesystem::path(file).stem().string();
  for (const std::string& e : string_list(m.require("envs"), 4096))
    g.envs.push_back(is_scenario_file_id(e) ? resolve_path(e, file) : e);
  if (m.has("agents")) {
    const Value av = m.get("agents");
    for (const Value& item : av.items(0, 16)) {
      const int k = item.choice(kAgents);
      if (std::find(g.agents.begin(), g.agents.end(), kAgents[k]) != g.agents.end()) item.fail("listed twice");
      g.agents.push_back(kAgents[k]);
    }
  }
  {
    std::set<long long> seen;
    for (const Value& item : m.require("seeds").items(1, 10000)) {
      g.seeds.push_back(item.integer(0, (1LL << 53)));
      if (!seen.insert(g.seeds.back()).second) item.fail("seed listed twice");
    }
  }
  if (m.has("steps")) g.steps = m.get("steps").integer(1, 2147483647);
  if (m.has("config")) g.config_file = resolve_path(m.get("config").string(4096), file);
  if (m.has("set")) g.sets = parse_sets(m.get("set"), g.set_lines);
  if (m.has("variants")) {
    const Value vv = m.get("variants");
    if (!vv.node().IsMap()) vv.fail("expected a mapping of named variants, got " + vv.describe());
    for (const auto& kv : vv.node()) {
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const Value item = vv.child(kv.second, "variants." + name, kv.first.Mark());
      if (name.empty() || name.find_first_of(" ,/\\\"'") != std::string::npos)
        item.fail("a variant name is plain text without spaces, commas, slashes or quotes");
      if (std::find(kAgents.begin(), kAgents.end(), name) != kAgents.end())
        item.fail("a variant may not reuse an agent's name");
      for (const auto& v : g.variants)
        if (v.name == name) item.fail("variant defined twice");
      if (!kv.second.IsMap()) item.fail("expected {agent: NAME, set: {...}}, got " + item.describe());
      const Map vm(item, {"agent", "set"});
      GridVariant var;
      var.name = name;
      var.agent = kAgents[vm.require("agent").choice(kAgents)];
      if (vm.has("set")) var.sets = parse_sets(vm.get("set"), var.set_lines);
      g.variants.push_back(var);
    }
  }
  if (g.agents.empty() && g.variants.empty())
    root.fail("the grid has no runs: give 'agents' or 'variants'");
  if (m.has("eval")) {
    const Map em(m.get("eval"), {"episodes"});
    if (em.has("episodes")) g.eval_episodes = static_cast<int>(em.get("episodes").integer(1, 10000));
  }
  if (m.has("costmap")) {
    const Map cm(m.get("costmap"), {"layouts", "grid"});
    g.costmap_layouts = cm.has("layouts") ? static_cast<int>(cm.get("layouts").integer(1, 1000)) : 1;
    if (cm.has("grid")) g.costmap_grid = static_cast<int>(cm.get("grid").integer(8, 2048));
  }
  return g;
}

}  // namespace

GridSpec parse_grid(const std::string& text, const std::string& file) {
  yaml::Errors errors(yaml::Errors::Mode::FirstThrows);  // a grid stops at its first problem
  yaml::Document doc(file, errors);
  try {
    yaml::guard_input(text, file, kMaxGridBytes, 32, "grid");
    yaml::guard_events(text, file, 200000, "grid");
    doc.parse(text, "invalid YAML: ");
    const Value root = doc.root();
    if (!root.node().IsMap()) root.fail("expected a mapping (name, envs, agents, seeds, steps, set, variants, eval, costmap), got " +
                                root.describe());
    return parse_root(root, file);
  } catch (const UscError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw UscError(doc.located(e.mark, "", "invalid YAML: " + e.msg));
  }
}

GridSpec load_grid(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw UscError(path + ": is a folder, expected a grid .yaml file");
  return parse_grid(read_file(path), path);
}

}  // namespace usc
