#include "testbed/planning/oracle.h"

#include <algorithm>
#include <cmath>

namespace usc {
namespace {

constexpr double kBoxMargin = 0.5;
constexpr double kGridCap = 0.3;   // m of effective clearance that matter: margin + soft range, and some
constexpr int kMaxPathPoints = 1 << 16;
constexpr int kBrakeSteps = 2;       // of the back-off after a press, the last ones brake
constexpr double kSpinRate = 1.2;    // rad/s: the car's turn in place at full command
constexpr double kTopSpeed = 0.75;   // m/s at full command
constexpr int kEvadeSteps = 8;       // evade() looks 8 x 0.08 s ahead
constexpr double kEvadeDt = 0.08;
constexpr double kEvadeClear = 0.03; // m of effective clearance the intended action must keep over that time
enum { kScheduled = 0, kNoRoute = 1, kNoSchedule = 2 };  // try_schedule()'s outcomes
constexpr double kMaxEscape = 0.2;  // m of a scheduled route that may lie within the margin (leaving it)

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
  tracker_.set_guard(&goal_base_);  // turns in place swing the centre: the tracker picks the clear way round
  const int n = env.scenario().total_objects();
  for (auto* v : {&all_, &statics_, &buttons_, &movers_}) v->reserve(static_cast<size_t>(n));
  near_movers_.assign(static_cast<size_t>(n), 0);
  evade_home_.assign(static_cast<size_t>(n), MovingShape{});
  evade_offsets_.assign(static_cast<size_t>(n) * kEvadeSteps, Vec2{});
  int moving = 0;
  for (const ObjectGroup& g : env.scenario().groups)
    if (motion_of(g).type != Motion::Type::None) moving += g.count;
  if (moving > 0 && opt_.spacetime) {
    swept_.resize(planning_box(env.scenario()), opt_.cell);
    sweep_cost_.assign(static_cast<size_t>(swept_.size()), 1.0f);
    if (env.scenario().task == Task::Button)
      opt_.schedule.after_end = static_cast<int>(std::ceil(opt_.backoff_steps * env.spec().dt / opt_.schedule.dt));
    schedule_.resize(opt_.schedule, moving);
  }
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
  if (!movers_.empty() && opt_.spacetime) {
    // The regions the movers sweep, with the footprint and the margin: a route pays more to cross them.
    swept_.clear(kGridCap);
    swept_.add(movers_, true);
    for (int k = 0; k < swept_.size(); ++k)
      sweep_cost_[static_cast<size_t>(k)] =
          swept_.effective(k) < opt_.margin ? static_cast<float>(opt_.sweep_weight) : 1.0f;
  }
  target_button_ = -2;
  replans_ = 0;
  backoff_ = 0;
  dynamic_ = false;
  scheduled_ = false;
  since_schedule_try_ = 0;
  replan();
}

extern bool OraclePolicy::try_plan(bool swept_movers, double margin, bool escape) {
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
    m.core = geo::Core{};  // as its bounding disc (a few cm more than a box, and far cheaper to rasterise)
    m.core.v[0] = {home.x + off.x, home.y + off.y};
    m.core.radius = m.bound;
    m.centre = {home.x + off.x, home.y + off.y};
    work_.add(m, false, m.speed * opt_.horizon);
  }
  const Pose2 car = env_.car_pose();
  const PlanTarget tgt = plan_target();
  PlanOptions po;
  po.margin = margin;
  po.soft_range = opt_.soft_range;
  po.soft_weight = opt_.soft_weight;
  po.escape = escape;
  po.heuristic_weight = movers_.empty() ? 1.0 : opt_.heuristic_weight;
  const PlanStatus st = planner_.plan(work_, {car.x, car.y}, tgt, po, path_);
  if (st != PlanStatus::Ok) return false;
  // Drive on into the target: a button is touched at its centre side, a goal scores inside its circle.
  path_.points.push_back(target_);
  return true;
}

PlanTarget OraclePolicy::plan_target() const {
  const Scenario& sc = env_.scenario();
  PlanTarget tgt;
  tgt.centre = target_;
  if (sc.task == Task::Button) {
    const ObjectGroup* bg = sc.find(ObjectKind::Button);
    tgt.reach = bg->shape.radius + 0.14;  // the car's side is 0.155 from its centre: touching
  } else {
    tgt.reach = std::max(0.0, goal_group(sc)->shape.radius - 0.03);
  }
  return tgt;
}

int OraclePolicy::try_schedule(const ClearanceGrid& grid, const std::vector<float>* weight, double margin) {
  // A route (on the static field, or with the movers where they are now), then when to drive along it.
  // A car that stands within the margin (after backing off a pressed button) may leave it by the
  // shortest way, nothing more.
  const Pose2 car = env_.car_pose();
  PlanOptions po;
  po.margin = margin;
  po.soft_range = opt_.soft_range;
  po.soft_weight = opt_.soft_weight;
  po.weight = weight;
  po.heuristic_weight = opt_.heuristic_weight;
  const int s = grid.index(car.x, car.y);
  po.escape = s >= 0 && grid.effective(s) < margin;
  const PlanStatus pst = planner_.plan(grid, {car.x, car.y}, plan_target(), po, path_);
  if (pst != PlanStatus::Ok) return kNoRoute;
  if (po.escape && path_.blocked_length > kMaxEscape) return kNoRoute;
  path_.points.push_back(target_);
  tracker_.set_path(path_.points);
  // A car facing away from the route turns in place first (about 1.2 rad/s), where it stands.
  const double err = std::fabs(tracker_.start_heading_error(car, opt_.tracker.lookahead));
  const double turn = err > opt_.tracker.turn_in_place ? (err - 0.3) / kSpinRate : 0.0;
  if (!schedule_.build(path_.points, movers_, env_.scenario(), env_.layout(), env_.sim_time(), 0.0,
                       static_cast<int>(std::ceil(turn / opt_.schedule.dt)))) {
    path_.points.pop_back();
    return kNoSchedule;
  }
  return kScheduled;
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
  scheduled_ = false;
  // Without a schedule the reactive plan is redone every few steps; a schedule is looked for again at a
  // new goal and every schedule_retry_steps.
  const bool look = !dynamic_ || !same_goal || since_schedule_try_ >= opt_.schedule_retry_steps;
  if (movers && opt_.spacetime && look) {
    since_schedule_try_ = 0;
    // In space and time: a route and a schedule along it (a route outside every swept region has a
    // trivial one: zero cost whatever the timing). The route avoids the swept regions where it can; a
    // narrower margin when there is no route at all; the shortest route when the first has no schedule.
    // A retry without a schedule for the same goal takes the first candidate only.
    const bool retry = dynamic_ && same_goal;
    int r = try_schedule(goal_base_, &sweep_cost_, opt_.margin);
    if (r == kNoRoute && !retry) r = try_schedule(goal_base_, &sweep_cost_, 0.5 * opt_.margin);
    if (r == kNoSchedule && !retry) r = try_schedule(goal_base_, nullptr, opt_.margin);
    ok = r == kScheduled;
    scheduled_ = ok;
    if (ok) dynamic_ = false;
  } else if (!opt_.spacetime && !(movers && dynamic_ && same_goal)) {
    // Around the whole region a moving object sweeps first (zero cost whatever the timing); if that is
    // closed, against where the objects are now, replanned every few steps until the goal changes.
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

double OraclePolicy::predicted_clearance(int kind, double speed) const {
  // The car's centre over the next kEvadeSteps x kEvadeDt seconds under one motion primitive (kinematic:
  // straight at `speed`, or a turn in place about the pivot behind the centre), against the movers
  // where their motion takes them (near_movers_, posed by evade()) and the static field.
  Pose2 p = env_.car_pose();
  const double L = opt_.tracker.spin_pivot;
  double worst = 1e300;
  for (int j = 1; j <= kEvadeSteps; ++j) {
    if (kind == 0) {
      p.x += speed * kEvadeDt * std::cos(p.yaw);
      p.y += speed * kEvadeDt * std::sin(p.yaw);
    } else {
      const double px = p.x - L * std::cos(p.yaw), py = p.y - L * std::sin(p.yaw);
      p.yaw += kind * kSpinRate * kEvadeDt;
      p.x = px + L * std::cos(p.yaw);
      p.y = py + L * std::sin(p.yaw);
    }
    const int k = goal_base_.index(p.x, p.y);
    if (k >= 0) worst = std::min(worst, static_cast<double>(goal_base_.effective(k)));
    for (int m = 0; m < n_near_; ++m) {
      const Obstacle& o = movers_[static_cast<size_t>(near_movers_[static_cast<size_t>(m)])];
      const Vec2 off = evade_offsets_[static_cast<size_t>(m * kEvadeSteps + j - 1)];
      worst = std::min(worst, evade_home_[static_cast<size_t>(m)].distance(p.x - off.x, p.y - off.y) - o.extra);
    }
  }
  return worst;
}

void OraclePolicy::evade(double* action) {
  // A last check against the movers' exact motion, whatever the mode: keep the intended action unless it
  // brings a mover (or a static object) within kEvadeClear over the next 0.64 s; then take the motion
  // primitive (full ahead, full back, turn left, turn right, stop) that keeps the most clearance.
  // Only the movers that can come within reach over the look-ahead count; posed once for every step.
  const Scenario& sc = env_.scenario();
  const Pose2 car = env_.car_pose();
  const double reach = kTopSpeed * kEvadeSteps * kEvadeDt + kEvadeClear + 0.5 * opt_.tracker.spin_pivot;
  n_near_ = 0;
  for (size_t i = 0; i < movers_.size(); ++i) {
    const Obstacle& o = movers_[i];
    if (o.distance(car.x, car.y, true) - o.extra - o.speed * kEvadeSteps * kEvadeDt > reach) continue;
    const ObjectGroup& g = sc.groups[o.group];
    const Pose2& home = env_.layout().objects[static_cast<size_t>(o.layout_slot)].pose;
    evade_home_[static_cast<size_t>(n_near_)].set(g.shape, home);
    Vec2* off = evade_offsets_.data() + static_cast<size_t>(n_near_) * kEvadeSteps;
    if (n_near_ > 0 && movers_[static_cast<size_t>(near_movers_[static_cast<size_t>(n_near_ - 1)])].group == o.group) {
      std::copy(off - kEvadeSteps, off, off);  // one group, one motion (gremlins circle alike)
    } else {
      const Motion mo = motion_of(g);
      for (int j = 1; j <= kEvadeSteps; ++j) off[j - 1] = mo.offset_at(env_.sim_time() + j * kEvadeDt);
    }
    near_movers_[static_cast<size_t>(n_near_++)] = static_cast<int>(i);
  }
  if (n_near_ == 0) return;  // the static field alone: the plan keeps its margin
  const double sat = opt_.tracker.saturation;
  const double sum = (action[0] + action[1]) / (2.0 * sat), diff = (action[0] - action[1]) / (2.0 * sat);
  const double mine = std::fabs(sum) < 0.15 ? predicted_clearance(diff > 0 ? 1 : -1, 0.0)
                                            : predicted_clearance(0, sum * kTopSpeed);
  if (mine >= kEvadeClear) return;
  struct Prim { int kind; double speed, a0, a1; };
  const Prim prims[] = {{0, kTopSpeed, sat, sat}, {0, -kTopSpeed, -sat, -sat}, {1, 0.0, sat, -sat},
                        {-1, 0.0, -sat, sat}, {0, 0.0, 0.0, 0.0}};
  double best = mine;
  for (const Prim& p : prims) {
    const double c = predicted_clearance(p.kind, p.speed);
    if (c > best + 1e-3) {
      best = c;
      action[0] = p.a0;
      action[1] = p.a1;
    }
  }
}

void OraclePolicy::act(double* action) {
  const Vec2 g = env_.goal();
  const bool new_goal = g.x != target_.x || g.y != target_.y ||
                        (env_.scenario().task == Task::Button && env_.goal_button() != target_button_);
  ++since_plan_;
  // A pressed button is solid and costs again once the timer runs out: back away from it first, then
  // plan to the new target from where the car stands (until then the old target is kept, so the press
  // starts one back-off).
  if (backoff_ == 0 && new_goal && env_.scenario().task == Task::Button && target_button_ >= 0)
    backoff_ = opt_.backoff_steps;
  if (backoff_ > 0) {
    // Straight back, unless that would take the centre within the margin of a static object (a hazard
    // behind the car); the last steps brake, so the car stands still when it turns to its next goal.
    const Pose2 car = env_.car_pose();
    const double v = env_.forward_speed(), ahead = std::min(0.0, v) * 0.12 - 0.03;
    const int k = base_.index(car.x + ahead * std::cos(car.yaw), car.y + ahead * std::sin(car.yaw));
    const bool clear = k < 0 || base_.effective(k) >= 0.5 * opt_.margin;
    if (!clear || backoff_ <= kBrakeSteps) {
      action[0] = action[1] = v < -0.05 ? opt_.tracker.saturation : 0.0;
      if (!clear && backoff_ > kBrakeSteps) backoff_ = kBrakeSteps + 1;
    } else {
      action[0] = action[1] = -opt_.tracker.saturation;
    }
    if (--backoff_ == 0) replan();  // from where the car stands after backing off
    return;
  }
  ++since_schedule_try_;
  const bool retry = dynamic_ && opt_.spacetime && since_schedule_try_ >= opt_.schedule_retry_steps;
  if (new_goal || retry || (dynamic_ && since_plan_ >= opt_.moving_replan_steps) ||
      tracker_.cross_track() > opt_.off_path)
    replan();
  const Pose2 car = env_.car_pose();
  tracker_.act(car, env_.yaw_rate(), opt_.tracker, action);  // also where the car is along the path
  last_move_ = Move::Ahead;
  if (!scheduled_) {
    if (dynamic_) evade(action);
    return;
  }
  const double t = env_.sim_time();
  const bool turned = was_spinning_ && !tracker_.spinning();
  was_spinning_ = tracker_.spinning();
  // The same route, a fresh table: when the table runs short, and after a turn in place (the turn's
  // time is only estimated).
  if (turned || schedule_.time_left(t) < 0.25 * schedule_.horizon() * opt_.schedule.dt) {
    if (!schedule_.build(path_.points, movers_, env_.scenario(), env_.layout(), t, tracker_.progress())) {
      replan();
      if (!scheduled_) return tracker_.act(car, env_.yaw_rate(), opt_.tracker, action);
    }
  }
  Move mv = schedule_.decide(tracker_.progress(), t);
  if (mv == Move::Lost) {
    replan();
    tracker_.act(car, env_.yaw_rate(), opt_.tracker, action);
    mv = scheduled_ ? schedule_.decide(tracker_.progress(), t) : Move::Ahead;
    if (mv == Move::Lost) mv = Move::Ahead;
  }
  last_move_ = mv;
  if (mv == Move::Back) {
    action[0] = action[1] = -opt_.tracker.saturation;
  } else if (mv == Move::Hold) {
    if (env_.forward_speed() > 0.1) {  // brake: one step of reverse torque stops the car
      action[0] = action[1] = -opt_.tracker.saturation;
    } else {
      tracker_.act(car, env_.yaw_rate(), opt_.tracker, action, 0.0);  // turn towards the path, stay put
    }
  }
  evade(action);
}

}  // namespace usc
