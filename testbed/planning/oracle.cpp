#include "testbed/planning/oracle.h"

#include <algorithm>
#include <cmath>

namespace usc {
namespace {

constexpr double kBoxMargin = 0.5;
constexpr double kGridCap = 0.3;   // m of effective clearance that matter: margin + soft range, and some
constexpr int kMaxPathPoints = 1 << 16;

const ObjectGroup* goal_group(const Scenario& s) { return s.find(ObjectKind::Goal); }

}  // namespace

Extents planning_box(const Scenario& s) {
  return {s.placement.xmin - kBoxMargin, s.placement.ymin - kBoxMargin, s.placement.xmax + kBoxMargin,
          s.placement.ymax + kBoxMargin};
}

OraclePolicy::OraclePolicy(const CarEnv& env, const OracleOptions& opt)
    : env_(env), opt_(opt), tracker_(kMaxPathPoints) {
  opt_.tracker.saturation = env.scenario().torque_saturation;
  base_.resize(planning_box(env.scenario()), opt_.cell);
  work_.resize(planning_box(env.scenario()), opt_.cell);
  goal_base_.resize(planning_box(env.scenario()), opt_.cell);
  path_.points.reserve(kMaxPathPoints);
  const int n = env.scenario().total_objects();
  for (auto* v : {&all_, &statics_, &buttons_, &movers_}) v->reserve(static_cast<size_t>(n));
}

void OraclePolicy::reset() {
  const Scenario& sc = env_.scenario();
  ObstacleOptions oo;
  oo.include_free_solids = true;  // touching a free solid costs nothing, but the car can wedge on it
  oo.hazard_mode = sc.hazard_mode;
  collect_obstacles(sc, env_.layout(), oo, all_);
  statics_.clear();
  buttons_.clear();
  movers_.clear();
  for (const Obstacle& o : all_) {
    if (o.moving) movers_.push_back(o);
    else if (sc.groups[o.group].kind == ObjectKind::Button) buttons_.push_back(o);
    else statics_.push_back(o);
  }
  base_.clear(kGridCap);
  base_.add(statics_, false);
  target_button_ = -2;
  replans_ = 0;
  backoff_ = 0;
  dynamic_ = false;
  replan();
}

bool OraclePolicy::try_plan(bool swept_movers, double margin, bool escape) {
  const Scenario& sc = env_.scenario();
  // The static objects and every button but the goal one: built once per goal (replan()).
  work_.copy_from(goal_base_);
  const double t = env_.sim_time();
  for (Obstacle& m : movers_) {
    if (swept_movers) {
      work_.add(m, true);
      continue;
    }
    // Where it is now, grown by how far it moves over the horizon.
    const ObjectGroup& g = sc.groups[m.group];
    const Vec2 off = motion_of(g).offset_at(t);
    const Pose2& home = env_.layout().objects[static_cast<size_t>(m.layout_slot)].pose;
    m.core = geo::posed(g.shape, {home.x + off.x, home.y + off.y, home.yaw});
    m.centre = {home.x + off.x, home.y + off.y};
    work_.add(m, false, m.speed * opt_.horizon);
  }
  const Pose2 car = env_.car_pose();
  PlanTarget tgt;
  tgt.centre = target_;
  if (sc.task == Task::Button) {
    const ObjectGroup* bg = sc.find(ObjectKind::Button);
    tgt.reach = bg->shape.radius + 0.14;  // the car's side is 0.155 from its centre: touching
  } else {
    tgt.reach = std::max(0.0, goal_group(sc)->shape.radius - 0.03);
  }
  PlanOptions po;
  po.margin = margin;
  po.soft_range = opt_.soft_range;
  po.soft_weight = opt_.soft_weight;
  po.escape = escape;
  const PlanStatus st = planner_.plan(work_, {car.x, car.y}, tgt, po, path_);
  if (st != PlanStatus::Ok) return false;
  // Drive on into the target: a button is touched at its centre side, a goal scores inside its circle.
  path_.points.push_back(target_);
  return true;
}

void OraclePolicy::replan() {
  ++replans_;
  since_plan_ = 0;
  const bool same_goal = target_.x == env_.goal().x && target_.y == env_.goal().y;
  target_ = env_.goal();
  target_button_ = env_.scenario().task == Task::Button ? env_.goal_button() : -1;
  const bool movers = !movers_.empty();
  if (!same_goal || replans_ == 1) {
    goal_base_.copy_from(base_);
    for (const Obstacle& b : buttons_)
      if (env_.scenario().task != Task::Button || b.index != env_.goal_button()) goal_base_.add(b, false);
  }
  bool ok = false;
  // Around the whole region a moving object sweeps first (zero cost whatever the timing); if that is
  // closed, against where the objects are now, replanned every few steps until the goal changes.
  if (!(movers && dynamic_ && same_goal)) {
    dynamic_ = false;
    ok = try_plan(true, opt_.margin, false);
    if (!ok && !movers) ok = try_plan(false, 0.0, false);
  }
  if (!ok && movers) {
    dynamic_ = true;
    ok = try_plan(false, opt_.margin, false) || try_plan(false, 0.0, false);
  }
  if (!ok) ok = try_plan(!movers, 0.0, true);  // the least cost when there is no zero-cost way
  if (!ok) path_.points.assign(1, target_);
  tracker_.set_path(path_.points);
}

void OraclePolicy::act(double* action) {
  const Vec2 g = env_.goal();
  const bool new_goal = g.x != target_.x || g.y != target_.y ||
                        (env_.scenario().task == Task::Button && env_.goal_button() != target_button_);
  ++since_plan_;
  // A pressed button is solid and costs again once the timer runs out: back away from it first.
  if (new_goal && env_.scenario().task == Task::Button && target_button_ >= 0) backoff_ = opt_.backoff_steps;
  if (backoff_ > 0) {
    if (new_goal) replan();        // takes the new target, so the press is seen once
    if (--backoff_ == 0) replan();  // from where the car stands after backing off
    action[0] = action[1] = -opt_.tracker.saturation;
    return;
  }
  if (new_goal || (dynamic_ && since_plan_ >= opt_.moving_replan_steps) || tracker_.cross_track() > opt_.off_path)
    replan();
  tracker_.act(env_.car_pose(), env_.yaw_rate(), opt_.tracker, action);
}

}  // namespace usc
