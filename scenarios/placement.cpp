// Layout sampling by extents and keepouts with the reference's retry rule (spec §3).
#include "scenarios/placement.h"

#include <cmath>
#include <string>

#include "common/error.h"
#include "common/text.h"

namespace usc {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

bool is_fixed(const Scenario& s, const PlacedObject& o) {
  return o.index < static_cast<int>(s.groups[o.group].poses.size());
}

// Far enough from an occupied point (spec §3: rejected when closer than k + k_j).
bool clear_of(double x, double y, double k, double ox, double oy, double ok) {
  const double dx = x - ox, dy = y - oy, r = k + ok;
  return dx * dx + dy * dy >= r * r;
}

std::string object_name(const Scenario& s, int idx, const Layout& l) {
  if (idx < 0) return "agent";
  const auto& o = l.objects[idx];
  return s.groups[o.group].name + "[" + std::to_string(o.index) + "]";
}

std::string extents_text(const Extents& e) {
  return "[" + join({format_number(e.xmin), format_number(e.ymin), format_number(e.xmax), format_number(e.ymax)}) + "]";
}

[[noreturn]] void fail(const Scenario& s, const Layout& l, int idx, const std::string& why) {
  const std::string file = s.file.empty() ? std::string("<scenario>") : s.file;
  const int line = idx < 0 ? 0 : s.groups[l.objects[idx].group].line;
  const int column = idx < 0 ? 0 : s.groups[l.objects[idx].group].column;
  throw UscError(located(file, line, column, object_name(s, idx, l), why));
}

}  // namespace

void sample_layout_into(const Scenario& s, Rng& rng, Layout& out, PlacementStats* stats) {
  const Extents& e = s.placement;
  const int n = s.total_objects();
  out.objects.resize(static_cast<size_t>(n));
  {
    int i = 0;
    for (int g = 0; g < static_cast<int>(s.groups.size()); ++g) {
      const auto& grp = s.groups[g];
      for (int j = 0; j < grp.count; ++j, ++i) {
        auto& o = out.objects[i];
        o.group = g;
        o.index = j;
        o.pose = j < static_cast<int>(grp.poses.size()) ? grp.poses[j] : Pose2{};
      }
    }
  }
  const bool agent_fixed = s.agent_pose.has_value();
  if (agent_fixed) out.agent = *s.agent_pose;

  // An object whose keepout leaves an empty draw range can never be placed: say so at once.
  auto check_room = [&](int idx, double k) {
    if (e.xmin + k > e.xmax - k || e.ymin + k > e.ymax - k)
      fail(s, out, idx,
           "cannot be placed: keepout " + format_number(k) + " leaves no room in placement extents " + extents_text(e) +
               "; reduce the keepout or enlarge placement.extents");
  };
  if (!agent_fixed) check_room(-1, s.agent_keepout);
  for (int i = 0; i < n; ++i)
    if (!is_fixed(s, out.objects[i])) check_room(i, keepout_of(s, out.objects[i]));

  if (stats) *stats = PlacementStats{};
  int furthest = -2;  // the object at which the best attempt stopped (-1: the agent)
  long long checks = 0;
  int attempts = 0;
  for (int attempt = 0; attempt < kMaxLayouts && checks <= kMaxPlacementChecks; ++attempt) {
    attempts = attempt + 1;
    if (stats) stats->layouts = attempt + 1;

    // Draws a position for object idx (-1: agent) clear of everything placed so far.
    auto place = [&](int idx, double k, Pose2& p) {
      const double x0 = e.xmin + k, x1 = e.xmax - k, y0 = e.ymin + k, y1 = e.ymax - k;
      for (int d = 0; d < kDrawsPerObject && checks <= kMaxPlacementChecks; ++d) {
        const double x = rng.uniform(x0, x1);
        const double y = rng.uniform(y0, y1);
        if (stats) ++stats->draws;
        bool ok = idx < 0 || clear_of(x, y, k, out.agent.x, out.agent.y, s.agent_keepout);
        checks += idx >= 0;
        for (int j = 0; ok && j < n; ++j) {
          if (j == idx) continue;
          const auto& o = out.objects[j];
          if (j < idx || is_fixed(s, o)) {
            ok = clear_of(x, y, k, o.pose.x, o.pose.y, keepout_of(s, o));
            ++checks;
          }
        }
        if (ok) {
          p.x = x;
          p.y = y;
          return true;
        }
      }
      return false;
    };

    int stopped = n;  // n: every object placed
    if (!agent_fixed) {
      if (place(-1, s.agent_keepout, out.agent)) out.agent.yaw = rng.uniform(0.0, kTwoPi);
      else stopped = -1;
    }
    for (int i = 0; stopped == n && i < n; ++i) {
      auto& o = out.objects[i];
      if (is_fixed(s, o)) continue;
      if (!place(i, keepout_of(s, o), o.pose)) { stopped = i; break; }
      o.pose.yaw = s.groups[o.group].random_yaw ? rng.uniform(0.0, kTwoPi) : 0.0;
    }
    if (stats) stats->checks = checks;
    if (stopped == n) return;
    if (stopped > furthest) furthest = stopped;
  }

  // Position of the stuck object in placement order (1-based, the agent first when it is sampled).
  const int position = furthest + (agent_fixed ? 1 : 2);
  const int total = n + (agent_fixed ? 0 : 1);
  const double k = furthest < 0 ? s.agent_keepout : keepout_of(s, out.objects[furthest]);
  const std::string tried = checks > kMaxPlacementChecks
                                ? std::to_string(attempts) + " layouts (stopped after " +
                                      std::to_string(kMaxPlacementChecks) + " clearance tests)"
                                : std::to_string(kMaxLayouts) + " layouts";
  fail(s, out, furthest,
       "cannot be placed: no position clear of the objects before it within " + std::to_string(kDrawsPerObject) +
           " draws, in any of " + tried + " (it is object " + std::to_string(position) +
           " of " + std::to_string(total) + " in placement order; keepout " + format_number(k) +
           ", placement extents " + extents_text(e) + "); reduce the counts or keepouts, or enlarge placement.extents");
}

Layout sample_layout(const Scenario& scenario, Rng& rng, PlacementStats* stats) {
  Layout l;
  sample_layout_into(scenario, rng, l, stats);
  return l;
}

std::optional<Vec2> sample_goal_position(const Scenario& s, double k,
                                         const std::vector<std::pair<Vec2, double>>& occupied, Rng& rng) {
  const Extents& e = s.placement;
  const double x0 = e.xmin + k, x1 = e.xmax - k, y0 = e.ymin + k, y1 = e.ymax - k;
  if (x0 > x1 || y0 > y1) return std::nullopt;
  for (int d = 0; d < kMaxGoalDraws; ++d) {
    const double x = rng.uniform(x0, x1);
    const double y = rng.uniform(y0, y1);
    bool ok = true;
    for (const auto& [p, kj] : occupied)
      if (!clear_of(x, y, k, p.x, p.y, kj)) { ok = false; break; }
    if (ok) return Vec2{x, y};
  }
  return std::nullopt;
}

}  // namespace usc
