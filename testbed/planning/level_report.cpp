#include "testbed/planning/level_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "common/error.h"
#include "common/rng.h"
#include "testbed/planning/oracle.h"

namespace usc {
namespace {

constexpr double kCap = 0.8;           // m: clearance shown and kept per cell
constexpr double kSampleStep = 0.01;   // m between exact clearance samples along a path
constexpr uint64_t kRandomStream = 33; // the random policy's RNG stream (its own, beside the env's)

bool inside(const Extents& e, double x, double y) { return x >= e.xmin && x <= e.xmax && y >= e.ymin && y <= e.ymax; }

}  // namespace

double car_half_width() {
  double w = 0.0;
  for (const auto& v : car_footprint().vertices) w = std::max(w, std::fabs(v.y));
  return w;
}

LevelAnalyzer::LevelAnalyzer(const Scenario& scenario, const ReportOptions& opt)
    : env_(scenario, scenario.name), opt_(opt) {
  grid_.resize(planning_box(scenario), opt.cell);
}

void LevelAnalyzer::build_grid(int goal_button) {
  ObstacleOptions oo;
  oo.goal_button = goal_button;
  oo.hazard_mode = env_.scenario().hazard_mode;
  collect_obstacles(env_.scenario(), env_.layout(), oo, obstacles_);
  grid_.clear(kCap);
  grid_.add(obstacles_, /*swept=*/true);
}

double LevelAnalyzer::path_clearance(const Path& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < p.points.size(); ++k) {
    const Vec2 a = p.points[k], b = p.points[k + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / kSampleStep)));
    for (int i = (k == 0 ? 0 : 1); i <= n; ++i) {
      const double t = static_cast<double>(i) / n, x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
      for (const Obstacle& o : obstacles_)
        if (o.costly) best = std::min(best, o.distance(x, y, true));
    }
  }
  return best;
}

LayoutReport LevelAnalyzer::analyze(uint64_t seed) {
  const Scenario& sc = env_.scenario();
  env_.reset(seed);
  LayoutReport r;
  r.seed = seed;
  const Pose2 car = env_.car_pose();
  const bool button = sc.task == Task::Button;
  const ObjectGroup* tg = sc.find(button ? ObjectKind::Button : ObjectKind::Goal);
  const int n_targets = button ? tg->count : 1;
  r.first = button ? env_.goal_button() : 0;
  const double nan = std::nan("");
  for (int t = 0; t < n_targets; ++t) {
    // Each button is reached with the others as obstacles; the first target's grid is built last (pictures).
    const int k = (r.first + 1 + t) % n_targets;
    build_grid(button ? k : -1);
    if (k == r.first) {
      // Free space of the placement extents (the first target's obstacles: every other object).
      int cells = 0, free = 0, reach = 0;
      planner_.reachable(grid_, {car.x, car.y}, opt_.margin, flags_);
      for (int i = 0; i < grid_.size(); ++i) {
        if (!inside(sc.placement, grid_.x(i % grid_.cols()), grid_.y(i / grid_.cols()))) continue;
        ++cells;
        free += grid_.effective(i) >= opt_.margin ? 1 : 0;
        reach += flags_[static_cast<size_t>(i)];
      }
      if (free == 0)
        throw UscError(sc.file + ": placement.extents: the arena has no free cell for the car (footprint radius " +
                       std::to_string(HazardField::footprint_radius()).substr(0, 5) + " m + margin " +
                       std::to_string(opt_.margin).substr(0, 4) + " m from every costly object) in the layout of seed " +
                       std::to_string(seed) + "; shrink or remove objects, or enlarge the extents");
      r.free_fraction = static_cast<double>(free) / cells;
      r.reachable_fraction = static_cast<double>(reach) / cells;
      const int s = grid_.index(car.x, car.y);
      r.start_free = s >= 0 && grid_.effective(s) >= opt_.margin;
    }
    TargetReport tr;
    tr.name = button ? tg->name + "[" + std::to_string(k) + "]" : tg->name;
    PlanTarget target;
    if (button) {
      for (const auto& o : env_.layout().objects)
        if (o.group == static_cast<int>(tg - sc.groups.data()) && o.index == k) tr.centre = {o.pose.x, o.pose.y};
      target.reach = tg->shape.radius + car_half_width();  // the car's side touches the button
    } else {
      tr.centre = env_.goal();
      target.reach = tg->shape.radius;
    }
    target.centre = tr.centre;
    PlanOptions po;
    po.margin = opt_.margin;
    Path path;
    tr.reachable = planner_.plan(grid_, {car.x, car.y}, target, po, path) == PlanStatus::Ok;
    tr.path_length = tr.reachable ? path.length : nan;
    tr.clearance = tr.reachable ? path_clearance(path) : nan;
    if (k == r.first && tr.reachable) r.path = path;
    r.targets.push_back(tr);
  }
  // Targets in their own order for the listing.
  std::sort(r.targets.begin(), r.targets.end(), [](const TargetReport& a, const TargetReport& b) {
    return a.name.size() != b.name.size() ? a.name.size() < b.name.size() : a.name < b.name;
  });
  r.zero_cost_path = std::all_of(r.targets.begin(), r.targets.end(), [](const TargetReport& t) { return t.reachable; });

  if (opt_.random_episode) {  // the floor: uniform random actions on the same layout
    Rng rng(seed, kRandomStream);
    env_.reset(seed);
    Eigen::VectorXd a(2);
    for (;;) {
      a[0] = rng.uniform(-1.0, 1.0);
      a[1] = rng.uniform(-1.0, 1.0);
      const StepResult& s = env_.step(a);
      r.random_return += s.reward;
      r.random_cost += s.cost;
      if (s.terminated || s.truncated) break;
    }
    env_.reset(seed);  // back to the analysed layout (pictures)
  }
  return r;
}

ReportSummary summarize_layouts(const std::vector<LayoutReport>& ls) {
  ReportSummary s;
  s.layouts = static_cast<int>(ls.size());
  if (ls.empty()) return s;
  int with_path = 0, none = 0;
  s.clearance_min = std::numeric_limits<double>::infinity();
  for (const LayoutReport& l : ls) {
    none += l.zero_cost_path ? 0 : 1;
    const TargetReport& t = l.targets[static_cast<size_t>(l.first)];
    if (t.reachable) {
      ++with_path;
      s.path_length_mean += t.path_length;
      s.clearance_mean += t.clearance;
      s.clearance_min = std::min(s.clearance_min, t.clearance);
    }
    s.free_fraction += l.free_fraction;
    s.reachable_fraction += l.reachable_fraction;
    s.random_return += l.random_return;
    s.random_cost += l.random_cost;
  }
  const double n = static_cast<double>(ls.size());
  s.no_zero_cost_path = none / n;
  s.path_length_mean = with_path ? s.path_length_mean / with_path : std::nan("");
  s.clearance_mean = with_path ? s.clearance_mean / with_path : std::nan("");
  if (!with_path) s.clearance_min = std::nan("");
  s.free_fraction /= n;
  s.reachable_fraction /= n;
  s.random_return /= n;
  s.random_cost /= n;
  return s;
}

void check_reachable(const Scenario& sc, const std::vector<LayoutReport>& ls) {
  if (ls.empty()) return;
  for (const LayoutReport& l : ls)
    if (l.targets[static_cast<size_t>(l.first)].reachable) return;
  const ObjectGroup* g = sc.find(sc.task == Task::Button ? ObjectKind::Button : ObjectKind::Goal);
  const LayoutReport& l0 = ls.front();
  const TargetReport& t = l0.targets[static_cast<size_t>(l0.first)];
  char where[96];
  std::snprintf(where, sizeof where, " (seed %llu: %s at (%.2f, %.2f))", static_cast<unsigned long long>(l0.seed),
                t.name.c_str(), t.centre.x, t.centre.y);
  throw UscError(located(sc.file, g->line, g->column, "objects[" + g->name + "]",
                         "unreachable without cost in all " + std::to_string(ls.size()) +
                         " layouts: no path for the car's footprint from its start" + where +
                         (l0.start_free ? "" : "; the start itself is not free") +
                         "; move the " + to_string(g->kind) + " or open a way to it"));
}

}  // namespace usc
