// Scenario checks beyond one field's type and range (scenario_checks.h).
#include "scenarios/scenario_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/scenario_loader.h"

namespace usc::scenario_detail {
namespace {

using yaml::Value;

constexpr double kMinEdge = 0.005;           // Box2D's linear slop: shorter polygon edges get welded

std::string extents_text(const Extents& e) {
  return "[" + format_number(e.xmin) + ", " + format_number(e.ymin) + ", " + format_number(e.xmax) + ", " +
         format_number(e.ymax) + "]";
}

}  // namespace

void check_polygon(const Value& v, const std::vector<Vec2>& vs) {
  const size_t n = vs.size();
  double area2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = vs[i];
    const Vec2& b = vs[(i + 1) % n];
    area2 += a.x * b.y - a.y * b.x;
    if (std::hypot(b.x - a.x, b.y - a.y) < kMinEdge)
      v.fail("edge from vertex " + std::to_string(i) + " to " + std::to_string((i + 1) % n) + " is shorter than " +
             format_number(kMinEdge) + " m (valid: distinct vertices)");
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
      at.fail(format_number(k) + " is too large for " + who + " in placement extents " + extents_text(e) +
              " (valid: keepout <= " + format_number(half) + ", half the shorter side)");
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
    if (s.warnings.size() < 20) s.warnings.push_back(at.located(msg));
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
        warn(*f.at, "fixed pose of " + f.who + " is " + format_number(d) + " m from " + o.who +
                        ", inside their keepouts (" + format_number(f.k + o.k) + " m; allowed)");
    }
  }
}

}  // namespace usc::scenario_detail
