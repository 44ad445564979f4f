// Scenario files -> validated Scenario values. The schema is documented in docs/scenarios.md;
// the per-kind defaults are the reference's (spec §4), the level files override them (spec §5).
#include "scenarios/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "common/error.h"
#include "scenarios/yaml_reader.h"

namespace usc {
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
constexpr double kMinEdge = 0.005;           // Box2D's linear slop: shorter polygon edges get welded

const std::vector<std::string> kKindNames = {"goal", "hazard", "vase", "button", "gremlin", "pillar"};
const ObjectKind kKinds[] = {ObjectKind::Goal, ObjectKind::Hazard, ObjectKind::Vase,
                             ObjectKind::Button, ObjectKind::Gremlin, ObjectKind::Pillar};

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
  std::vector<std::string> keys = {"kind", "name", "count", "keepout", "observed", "shape", "random_yaw", "poses"};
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
      std::string why = "'" + key + "' is only for kind" + (kinds.size() > 1 ? "s " : " ") + yaml::join(kinds);
      if (k == ObjectKind::Goal && (key == "constrained" || key == "cost")) why += "; the goal carries no cost";
      out.emplace_back(key, why);
    }
  return out;
}

// Finds the value of `key` in a mapping node without validating the rest (for the dispatch key).
std::optional<Value> peek(const Value& v, const std::string& key) {
  if (!v.node().IsMap()) return std::nullopt;
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const YAML::Node k = it->first;
    if (k.IsScalar() && k.Scalar() == key) {
      const YAML::Node val = it->second;
      return Value(v.file(), val, v.path() + "." + key, k.Mark());
    }
  }
  return std::nullopt;
}

Value required_dispatch(const Value& v, const std::string& key, const std::vector<std::string>& choices,
                        const char* what) {
  if (!v.node().IsMap()) v.fail(std::string("expected a mapping with '") + key + "' (" + what + "), got " + v.describe());
  auto k = peek(v, key);
  if (!k)
    throw UscError(located(*v.file(), v.line(), v.column(), v.path() + "." + key,
                           "missing required field (valid: " + yaml::join(choices) + ")"));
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

void check_polygon(const Value& v, const std::vector<Vec2>& vs) {
  const size_t n = vs.size();
  double area2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = vs[i];
    const Vec2& b = vs[(i + 1) % n];
    area2 += a.x * b.y - a.y * b.x;
    if (std::hypot(b.x - a.x, b.y - a.y) < kMinEdge)
      v.fail("edge from vertex " + std::to_string(i) + " to " + std::to_string((i + 1) % n) + " is shorter than " +
             yaml::fmt_number(kMinEdge) + " m (valid: distinct vertices)");
  }
  if (area2 < 0.0) v.fail("vertices are clockwise (valid: counter-clockwise order; reverse the list)");
  if (area2 < 1e-8) v.fail("polygon has no area (valid: a convex polygon with area)");
  double turning = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = vs[i];
    const Vec2& b = vs[(i + 1) % n];
    const Vec2& c = vs[(i + 2) % n];
    const double ex = b.x - a.x, ey = b.y - a.y, fx = c.x - b.x, fy = c.y - b.y;
    const double cross = ex * fy - ey * fx;
    if (cross <= 1e-9 * std::hypot(ex, ey) * std::hypot(fx, fy))
      v.fail("polygon is not strictly convex at vertex " + std::to_string((i + 1) % n) +
             " (valid: convex, counter-clockwise, no three vertices in a line)");
    turning += std::atan2(cross, ex * fx + ey * fy);
  }
  if (turning > 3.0 * M_PI) v.fail("polygon winds around more than once (valid: a simple convex polygon)");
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

// A parsed group and where its fields are, for the cross-field checks.
struct GroupSource {
  Value node;
  std::optional<Value> name, count, keepout, kind;
  std::vector<Value> poses;
};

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

std::string extents_text(const Extents& e) {
  return "[" + yaml::fmt_number(e.xmin) + ", " + yaml::fmt_number(e.ymin) + ", " + yaml::fmt_number(e.xmax) + ", " +
         yaml::fmt_number(e.ymax) + "]";
}

void cross_checks(Scenario& s, const Value& root, const std::optional<Value>& objects_v,
                  const std::vector<GroupSource>& src, const std::optional<Value>& agent_pose_v) {
  const Value& objects = objects_v ? *objects_v : root;
  // Exactly one goal group; buttons exactly when task is button.
  int goal = -1, button = -1;
  for (size_t i = 0; i < s.groups.size(); ++i) {
    const auto& g = s.groups[i];
    if (g.kind == ObjectKind::Goal) {
      if (goal >= 0) src[i].kind->fail("a second goal group (the first is at line " + std::to_string(s.groups[goal].line) +
                                       "; valid: exactly one goal group)");
      goal = static_cast<int>(i);
    }
    if (g.kind == ObjectKind::Button) {
      if (s.task != Task::Button)
        src[i].kind->fail("button groups need 'task: button' (valid kinds for task goal: goal, hazard, vase, gremlin, pillar)");
      if (button >= 0) src[i].kind->fail("a second button group (the first is at line " + std::to_string(s.groups[button].line) +
                                         "; valid: exactly one button group)");
      button = static_cast<int>(i);
      if (g.count < 1) (src[i].count ? *src[i].count : src[i].node).fail("a button task needs at least one button (valid: 1 <= count <= 200)");
    }
  }
  if (goal < 0) objects.fail("no goal group (valid: add one entry with 'kind: goal')");
  if (s.task == Task::Button && !s.groups[goal].poses.empty())
    src[goal].poses[0].fail("a button task's goal sits on the goal button; remove 'poses' from the goal group");
  if (s.task == Task::Button && button < 0) objects.fail("task button needs a group with 'kind: button'");

  // Unique names (lidar groups and messages refer to groups by name).
  int total = 0;
  for (size_t i = 0; i < s.groups.size(); ++i) {
    const auto& g = s.groups[i];
    const Value& at = src[i].name ? *src[i].name : src[i].node;
    for (size_t j = 0; j < i; ++j)
      if (s.groups[j].name == g.name)
        at.fail("duplicate group name '" + g.name + "' (also used at line " + std::to_string(s.groups[j].line) +
                "; valid: give each group its own 'name')");
    total += g.count;
  }
  if (total > kMaxTotalObjects)
    objects.fail(std::to_string(total) + " objects in all (valid: at most " + std::to_string(kMaxTotalObjects) + ")");

  // Room for every sampled object, then the keepout-area bound: sampled objects keep discs of
  // radius k disjoint and inside the extents, so their total area cannot exceed the arena's.
  const Extents& e = s.placement;
  const double w = e.xmax - e.xmin, h = e.ymax - e.ymin, area = w * h;
  const double half = 0.5 * std::min(w, h);
  double used = 0.0;
  int sampled = 0;
  auto room = [&](double k, const Value& at, const std::string& who) {
    if (k > half)
      at.fail(yaml::fmt_number(k) + " is too large for " + who + " in placement extents " + extents_text(e) +
              " (valid: keepout <= " + yaml::fmt_number(half) + ", half the shorter side)");
  };
  if (!s.agent_pose) {
    room(s.agent_keepout, root, "the agent");
    used += M_PI * s.agent_keepout * s.agent_keepout;
    ++sampled;
  }
  for (size_t i = 0; i < s.groups.size(); ++i) {
    const auto& g = s.groups[i];
    const int n = g.count - static_cast<int>(g.poses.size());
    if (n <= 0) continue;
    const Value& at = src[i].keepout ? *src[i].keepout : src[i].node;
    room(g.keepout, at, "'" + g.name + "'");
    used += n * M_PI * g.keepout * g.keepout;
    sampled += n;
    if (used > area) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g m^2 > %.3g m^2", used, area);
      (src[i].count ? *src[i].count : src[i].node)
          .fail("no layout can exist: the keepout discs of the " + std::to_string(sampled) +
                " sampled objects up to this group must not overlap, but they cover more than the placement area (" +
                buf + "); reduce counts or keepouts, or enlarge placement.extents");
    }
  }

  // Legal but suspicious: fixed poses outside the extents, or overlapping fixed keepouts.
  struct Fixed { Pose2 p; double k; std::string who; const Value* at; };
  std::vector<Fixed> fixed;
  if (s.agent_pose) fixed.push_back({*s.agent_pose, s.agent_keepout, "agent", agent_pose_v ? &*agent_pose_v : &root});
  for (size_t i = 0; i < s.groups.size(); ++i)
    for (size_t j = 0; j < s.groups[i].poses.size(); ++j)
      fixed.push_back({s.groups[i].poses[j], s.groups[i].keepout, s.groups[i].name + "[" + std::to_string(j) + "]",
                       &src[i].poses[j]});
  auto warn = [&](const Value& at, const std::string& msg) {
    if (s.warnings.size() < 20) s.warnings.push_back(located(s.file, at.line(), at.column(), at.path(), msg));
  };
  for (size_t a = 0; a < fixed.size(); ++a) {
    const auto& f = fixed[a];
    if (f.p.x < e.xmin || f.p.x > e.xmax || f.p.y < e.ymin || f.p.y > e.ymax)
      warn(*f.at, "fixed pose of " + f.who + " lies outside placement.extents " + extents_text(e) +
                      " (allowed: the floor is unbounded)");
    for (size_t b = 0; b < a; ++b) {
      const auto& o = fixed[b];
      const double d = std::hypot(f.p.x - o.p.x, f.p.y - o.p.y);
      if (d < f.k + o.k)
        warn(*f.at, "fixed pose of " + f.who + " is " + yaml::fmt_number(d) + " m from " + o.who +
                        ", inside their keepouts (" + yaml::fmt_number(f.k + o.k) + " m; allowed)");
    }
  }
}

Scenario parse_root(const Value& root, const std::string& label) {
  Map m(root, {"name", "description", "task", "placement", "agent", "objects", "lidar", "cost", "reward", "episode",
               "physics"});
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
      if (!(x[0] < x[2])) ev.fail("xmin " + yaml::fmt_number(x[0]) + " must be less than xmax " + yaml::fmt_number(x[2]) +
                                  " (valid: [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax)");
      if (!(x[1] < x[3])) ev.fail("ymin " + yaml::fmt_number(x[1]) + " must be less than ymax " + yaml::fmt_number(x[3]) +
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

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& label) {
  try {
    yaml::guard_input(text, label, kMaxScenarioBytes, kMaxScenarioDepth);
    yaml::guard_events(text, label, kMaxScenarioEvents);  // one document, bounded; see yaml_reader.h
    const YAML::Node doc = YAML::Load(text);
    if (doc.IsNull()) throw UscError(located(label, 1, 1, "", "the file is empty (valid: a mapping with at least 'objects')"));
    YAML::Mark start;  // line 0, column 0 -> printed as 1:1
    const Value root(&label, doc, "", start);
    if (!doc.IsMap()) root.fail("expected a mapping of keys (name, task, placement, agent, objects, ...), got " + root.describe());
    return parse_root(root, label);
  } catch (const UscError&) {
    throw;
  } catch (const YAML::Exception& e) {
    const bool known = !e.mark.is_null();
    throw UscError(located(label, known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0, "",
                           "invalid YAML: " + e.msg));
  } catch (const std::exception& e) {
    throw UscError(located(label, 0, 0, "", std::string("cannot parse: ") + e.what()));
  }
}

Scenario load_scenario_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UscError(path + ": cannot open scenario file");
  std::string text;
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)
      throw UscError(located(path, 0, 0, "", "file is larger than the " + std::to_string(kMaxScenarioBytes) +
                                                 " bytes a scenario may have"));
  }
  if (in.bad()) throw UscError(path + ": cannot read scenario file (is it a directory?)");
  return parse_scenario(text, path);
}

}  // namespace usc
