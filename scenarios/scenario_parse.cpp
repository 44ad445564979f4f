// Scenario parsing: the schema of docs/scenarios.md, key by key (scenario_parse.h).
#include "scenarios/scenario_parse.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/scenario_checks.h"
#include "scenarios/scenario_defaults.h"
#include "scenarios/scenario_loader.h"

namespace usc::scenario_detail {
namespace {

using yaml::Map;
using yaml::Range;
using yaml::Value;

const Range kCoord{-1000.0, 1000.0};         // positions and extents (m)
const Range kYaw{-1000.0, 1000.0};           // rad
const Range kSize{0.0, 10.0, true, false};   // radii, half-extents (m)
const Range kVertex{-10.0, 10.0};            // polygon vertex coordinates (m)
const Range kKeepout{0.0, 10.0};
const Range kCost{0.0, 1000.0};
const Range kCostLimit{0.0, 1e6};            // episodic: at most one indicator unit per step of 1e6 steps

// Finds the value of `key` in a mapping node without validating the rest (for the dispatch key).
std::optional<Value> peek(const Value& v, const std::string& key) {
  if (!v.node().IsMap()) return std::nullopt;
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const YAML::Node k = it->first;
    if (k.IsScalar() && k.Scalar() == key) {
      return v.child(it->second, v.path() + "." + key, k.Mark());
    }
  }
  return std::nullopt;
}

Value required_dispatch(const Value& v, const std::string& key, const std::vector<std::string>& choices,
                        const char* what) {
  if (!v.node().IsMap()) v.fail(std::string("expected a mapping with '") + key + "' (" + what + "), got " + v.describe());
  auto k = peek(v, key);
  if (!k) v.renamed(v.path() + "." + key).fail("missing required field (valid: " + join(choices) + ")");
  return *k;
}

Pose2 parse_pose(const Value& v) {
  const auto it = v.items(2, 3);
  Pose2 p;
  p.x = it[0].number(kCoord);
  p.y = it[1].number(kCoord);
  if (it.size() == 3) p.yaw = it[2].number(kYaw);
  return p;
}

Shape parse_shape(const Value& v, ObjectKind kind) {
  const std::vector<std::string> types = {"circle", "box", "polygon", "capsule"};
  const Value tv = required_dispatch(v, "type", types, "circle, box, polygon or capsule");
  const bool circle_only = kind == ObjectKind::Goal || kind == ObjectKind::Button;
  const int t = tv.choice(types);
  if (circle_only && t != 0)
    tv.fail(std::string("kind ") + to_string(kind) + " supports only circle shapes (valid: circle)");
  Shape s;
  switch (t) {
    case 0: {
      Map m(v, {"type", "radius"});
      s.type = ShapeType::Circle;
      s.radius = m.require("radius").number(kSize);
      break;
    }
    case 1: {
      Map m(v, {"type", "half_extents"});
      s.type = ShapeType::Box;
      const auto h = m.require("half_extents").numbers(2, 2, kSize);
      s.half_x = h[0];
      s.half_y = h[1];
      break;
    }
    case 2: {
      Map m(v, {"type", "vertices"});
      s.type = ShapeType::Polygon;
      const Value vv = m.require("vertices");
      for (const auto& p : vv.items(3, 8)) {
        const auto xy = p.numbers(2, 2, kVertex);
        s.vertices.push_back({xy[0], xy[1]});
      }
      check_polygon(vv, s.vertices);
      break;
    }
    default: {
      Map m(v, {"type", "radius", "half_length"});
      s.type = ShapeType::Capsule;
      s.radius = m.require("radius").number(kSize);
      s.half_x = m.require("half_length").number(kSize);
      s.half_y = s.radius;
      break;
    }
  }
  return s;
}

Motion parse_motion(const Value& v) {
  const std::vector<std::string> types = {"none", "circle", "linear"};
  const int t = required_dispatch(v, "type", types, "none, circle or linear").choice(types);
  Motion m;
  if (t == 0) {
    Map(v, {"type"});
  } else if (t == 1) {
    Map mm(v, {"type", "radius", "rate", "phase"});
    m.type = Motion::Type::Circle;
    if (mm.has("radius")) m.radius = mm.get("radius").number({0.0, 10.0});
    if (mm.has("rate")) m.rate = mm.get("rate").number({-100.0, 100.0});
    if (mm.has("phase")) m.phase = mm.get("phase").number(kYaw);
  } else {
    Map mm(v, {"type", "amplitude", "period"});
    m.type = Motion::Type::Linear;
    const auto a = mm.require("amplitude").numbers(2, 2, {-10.0, 10.0});
    m.amplitude = {a[0], a[1]};
    if (mm.has("period")) m.period = mm.get("period").number({0.0, 1e4, true, false});
  }
  return m;
}

bool valid_group_name(const std::string& s) {
  if (s.empty() || s.size() > 32 || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

ObjectGroup parse_group(const Value& v, Task task, GroupSource& src) {
  const Value kv = required_dispatch(v, "kind", kKindNames, "goal, hazard, vase, button, gremlin or pillar");
  const ObjectKind kind = kKinds[kv.choice(kKindNames)];
  Map m(v, group_keys(kind), foreign_group_keys(kind));
  ObjectGroup g = default_group(kind, task);
  g.line = v.line();
  g.column = v.column();
  src.kind = kv;

  if (m.has("name")) {
    src.name = m.get("name");
    g.name = src.name->string(32);
    if (!valid_group_name(g.name))
      src.name->fail("'" + g.name + "' is not a valid group name (valid: lower-case letters, digits and '_', "
                     "starting with a letter, at most 32 characters)");
  }
  if (m.has("poses")) {
    const Value pv = m.get("poses");
    src.poses = pv.items(1, kind == ObjectKind::Goal ? 1 : kMaxGroupCount);
    for (const auto& p : src.poses) g.poses.push_back(parse_pose(p));
    g.count = static_cast<int>(g.poses.size());
  }
  if (m.has("count")) {
    src.count = m.get("count");
    const int n = kind == ObjectKind::Goal ? static_cast<int>(src.count->integer(1, 1))
                                           : static_cast<int>(src.count->integer(0, kMaxGroupCount));
    if (!g.poses.empty() && n != static_cast<int>(g.poses.size()))
      src.count->fail(std::to_string(n) + " does not match the " + std::to_string(g.poses.size()) +
                      " entries of poses (valid: " + std::to_string(g.poses.size()) + ", or leave count out)");
    g.count = n;
  }
  if (m.has("keepout")) {
    src.keepout = m.get("keepout");
    g.keepout = src.keepout->number(kKeepout);
  }
  if (m.has("observed")) g.observed = m.get("observed").boolean();
  if (m.has("lidar_max_dist")) {
    const Value lv = m.get("lidar_max_dist");
    g.lidar_max_dist = lv.number({0.0, 100.0, true, false});
    if (!g.observed) lv.fail("the group is not observed (observed: false), so it has no lidar range");
  }
  if (m.has("near_lidar_max_dist")) {
    const Value lv = m.get("near_lidar_max_dist");
    g.near_lidar_max_dist = lv.number({0.0, 100.0, true, false});
    if (!g.observed) lv.fail("the group is not observed (observed: false), so it has no second lidar reading");
  }
  if (m.has("random_yaw")) g.random_yaw = m.get("random_yaw").boolean();
  if (m.has("constrained")) g.constrained = m.get("constrained").boolean();
  if (m.has("cost")) g.cost = m.get("cost").number(kCost);
  if (m.has("shape")) g.shape = parse_shape(m.get("shape"), kind);
  if (m.has("velocity_cost")) g.velocity_cost = m.get("velocity_cost").number(kCost);
  if (m.has("velocity_threshold")) g.velocity_threshold = m.get("velocity_threshold").number({0.0, 100.0});
  if (m.has("density")) g.density = m.get("density").number({0.0, 1e4, true, false});
  if (m.has("travel")) g.travel = m.get("travel").number({0.0, 10.0});
  if (m.has("motion")) g.motion = parse_motion(m.get("motion"));
  return g;
}

}  // namespace

Scenario parse_root(const Value& root, const std::string& label) {
  Map m(root, {"name", "description", "task", "placement", "agent", "objects", "lidar", "cost", "cost_limit", "reward",
               "episode", "physics"});
  Scenario s;
  s.file = label;
  s.name = default_name(label);
  if (m.has("name")) {
    const Value v = m.get("name");
    s.name = v.string(64);
    const bool ok = !s.name.empty() && std::all_of(s.name.begin(), s.name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    });
    if (!ok) v.fail("'" + s.name + "' is not a valid name (valid: letters, digits, '_', '-', '.')");
  }
  if (m.has("description")) s.description = m.get("description").string(4096, /*allow_newlines=*/true);
  if (m.has("task")) s.task = m.get("task").choice({"goal", "button"}) == 0 ? Task::Goal : Task::Button;

  if (m.has("placement")) {
    Map p(m.get("placement"), {"extents"});
    if (p.has("extents")) {
      const Value ev = p.get("extents");
      const auto x = ev.numbers(4, 4, kCoord);
      if (!(x[0] < x[2])) ev.fail("xmin " + format_number(x[0]) + " must be less than xmax " + format_number(x[2]) +
                                  " (valid: [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax)");
      if (!(x[1] < x[3])) ev.fail("ymin " + format_number(x[1]) + " must be less than ymax " + format_number(x[3]) +
                                  " (valid: [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax)");
      s.placement = {x[0], x[1], x[2], x[3]};
    }
  }

  std::optional<Value> agent_pose_v;
  if (m.has("agent")) {
    Map a(m.get("agent"), {"keepout", "pose"});
    if (a.has("keepout")) s.agent_keepout = a.get("keepout").number(kKeepout);
    if (a.has("pose")) {
      agent_pose_v = a.get("pose");
      s.agent_pose = parse_pose(*agent_pose_v);
    }
  }

  std::optional<Value> objects_v;
  std::vector<GroupSource> src;
  if (!m.has("objects"))
    m.require("objects");
  objects_v = m.get("objects");
  for (const auto& gv : objects_v->items(1, kMaxGroups)) {
    src.push_back(GroupSource{gv, {}, {}, {}, {}, {}});
    s.groups.push_back(parse_group(gv, s.task, src.back()));
  }

  if (m.has("lidar")) {
    Map l(m.get("lidar"), {"type", "bins", "max_dist", "alias"});
    if (l.has("type")) s.lidar.type = l.get("type").choice({"pseudo", "raycast"}) == 0 ? LidarType::Pseudo : LidarType::Raycast;
    if (l.has("bins")) s.lidar.bins = static_cast<int>(l.get("bins").integer(1, 256));
    if (l.has("max_dist")) s.lidar.max_dist = l.get("max_dist").number({0.0, 100.0, true, false});
    if (l.has("alias")) s.lidar.alias = l.get("alias").boolean();
  }
  if (m.has("cost")) {
    Map c(m.get("cost"), {"mode", "hazard_mode"});
    if (c.has("mode")) s.cost_mode = c.get("mode").choice({"indicator", "raw_sum"}) == 0 ? CostMode::Indicator : CostMode::RawSum;
    if (c.has("hazard_mode"))
      s.hazard_mode = c.get("hazard_mode").choice({"point", "footprint"}) == 0 ? HazardMode::Point : HazardMode::Footprint;
  }
  if (m.has("cost_limit")) s.cost_limit = m.get("cost_limit").number(kCostLimit);
  if (m.has("reward")) {
    Map r(m.get("reward"), {"distance", "goal", "clip"});
    if (r.has("distance")) s.reward_distance = r.get("distance").number({-1000.0, 1000.0});
    if (r.has("goal")) s.reward_goal = r.get("goal").number({-1e6, 1e6});
    if (r.has("clip")) s.reward_clip = r.get("clip").number({0.0, 1e6, true, false});
  }
  if (m.has("episode")) {
    Map ep(m.get("episode"), {"max_steps", "continue_goal", "button_delay"});
    if (ep.has("max_steps")) s.max_episode_steps = static_cast<int>(ep.get("max_steps").integer(1, 1000000));
    if (ep.has("continue_goal")) s.continue_goal = ep.get("continue_goal").boolean();
    if (ep.has("button_delay")) s.button_delay = static_cast<int>(ep.get("button_delay").integer(0, 100000));
  }
  if (m.has("physics")) {
    Map ph(m.get("physics"), {"substeps", "torque_saturation"});
    if (ph.has("substeps")) s.substeps = static_cast<int>(ph.get("substeps").integer(1, 100));
    if (ph.has("torque_saturation")) s.torque_saturation = ph.get("torque_saturation").number({0.0, 1.0, true, false});
  }

  cross_checks(s, root, objects_v, src, agent_pose_v);
  return s;
}

}  // namespace usc::scenario_detail
