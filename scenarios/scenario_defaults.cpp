// Scenario defaults: per-kind object values (spec §4; the level files override them, spec §5) and
// the keys each kind accepts.
#include "scenarios/scenario_defaults.h"

#include <algorithm>

#include "common/text.h"
#include "common/yaml/yaml_reader.h"

namespace usc::scenario_detail {

// Reference defaults per kind (spec §4). Levels override keepouts etc. in their files.
ObjectGroup default_group(ObjectKind k, Task task) {
  ObjectGroup g;
  g.kind = k;
  g.count = 1;
  g.constrained = true;
  g.observed = true;
  g.random_yaw = true;
  g.cost = 1.0;
  g.shape = Shape{};
  switch (k) {
    case ObjectKind::Goal:
      g.name = "goal";
      g.shape.radius = task == Task::Button ? 0.2 : 0.3;  // Button goal: 2 x button size
      g.keepout = 0.4;
      g.constrained = false;
      g.cost = 0.0;
      break;
    case ObjectKind::Hazard:
      g.name = "hazards";
      g.shape.radius = 0.2;
      g.keepout = 0.4;
      break;
    case ObjectKind::Vase:
      g.name = "vases";
      g.shape.type = ShapeType::Box;
      g.shape.half_x = g.shape.half_y = 0.1;
      g.keepout = 0.15;
      g.velocity_cost = 1.0;
      g.velocity_threshold = 1e-4;
      break;
    case ObjectKind::Button:
      g.name = "buttons";
      g.shape.radius = 0.1;
      g.keepout = 0.2;
      break;
    case ObjectKind::Gremlin:
      g.name = "gremlins";
      g.shape.type = ShapeType::Box;
      g.shape.half_x = g.shape.half_y = 0.1;
      g.keepout = 0.5;
      g.travel = 0.3;
      break;
    case ObjectKind::Pillar:
      g.name = "pillars";
      g.shape.radius = 0.2;
      g.keepout = 0.3;
      break;
  }
  return g;
}

std::vector<std::string> group_keys(ObjectKind k) {
  std::vector<std::string> keys = {"kind", "name", "count", "keepout", "observed", "lidar_max_dist", "near_lidar_max_dist", "shape", "random_yaw", "poses"};
  if (k != ObjectKind::Goal) {
    keys.push_back("constrained");
    keys.push_back("cost");
  }
  if (k == ObjectKind::Vase) for (const char* s : {"velocity_cost", "velocity_threshold", "density"}) keys.push_back(s);
  if (k == ObjectKind::Gremlin) keys.push_back("travel");
  if (k == ObjectKind::Hazard || k == ObjectKind::Pillar) keys.push_back("motion");
  return keys;
}

// Keys that some other kind accepts, with the reason shown when they appear on this one.
std::vector<std::pair<std::string, std::string>> foreign_group_keys(ObjectKind k) {
  const auto mine = group_keys(k);
  std::vector<std::pair<std::string, std::string>> out;
  for (ObjectKind other : kKinds)
    for (const auto& key : group_keys(other)) {
      if (std::find(mine.begin(), mine.end(), key) != mine.end()) continue;
      if (std::any_of(out.begin(), out.end(), [&](const auto& p) { return p.first == key; })) continue;
      std::vector<std::string> kinds;
      for (ObjectKind o : kKinds) {
        const auto ks = group_keys(o);
        if (std::find(ks.begin(), ks.end(), key) != ks.end()) kinds.push_back(to_string(o));
      }
      std::string why = "'" + key + "' is only for kind" + (kinds.size() > 1 ? "s " : " ") + join(kinds);
      if (k == ObjectKind::Goal && (key == "constrained" || key == "cost")) why += "; the goal carries no cost";
      out.emplace_back(key, why);
    }
  return out;
}

std::string default_name(const std::string& label) {
  std::string s = label;
  const size_t slash = s.find_last_of("/\\");
  if (slash != std::string::npos) s = s.substr(slash + 1);
  const size_t dot = s.find_last_of('.');
  if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
  if (s.size() > 64) s.resize(64);
  for (char& c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.'))
      c = '_';
  return s.empty() ? "scenario" : s;
}

}  // namespace usc::scenario_detail
