#include "testbed/car/car_env.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "scenarios/placement.h"
#include "testbed/car/car_world.h"
#include "testbed/car/lidar.h"

namespace usc {
namespace {

constexpr double kEnvDt = 0.04;        // spec §1: 10 x 0.004 s
constexpr double kCasterX = 0.1;       // ball caster ahead of the chassis centre (heading frame)
constexpr double kCasterRadius = 0.05;
constexpr double kGravity = 9.81;

double dist(const Vec2& a, double x, double y) { return std::hypot(a.x - x, a.y - y); }

}  // namespace

int car_observation_dim(const Scenario& scenario) {
  return kCarSensorDims + scenario.lidar.bins * (scenario.observed_lidar_groups() + scenario.near_lidar_readings());
}

EnvSpec car_env_spec(const Scenario& scenario, const std::string& id) {
  int goals = -1, buttons = -1;
  for (size_t g = 0; g < scenario.groups.size(); ++g) {
    if (scenario.groups[g].kind == ObjectKind::Goal && goals < 0) goals = static_cast<int>(g);
    if (scenario.groups[g].kind == ObjectKind::Button && buttons < 0) buttons = static_cast<int>(g);
  }
  if (goals < 0) throw UscError(scenario.file + ": objects: a car level needs one group of kind 'goal'");
  if (scenario.task == Task::Button && (buttons < 0 || scenario.groups[buttons].count < 1))
    throw UscError(scenario.file + ": objects: a button task needs at least one object of kind 'button'");
  EnvSpec spec;
  const int n = car_observation_dim(scenario);
  spec.id = id;
  spec.observation_space.shape = {n};
  spec.observation_space.low = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  spec.observation_space.high = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  spec.observation_space.low.tail(n - kCarSensorDims).setZero();
  spec.observation_space.high.tail(n - kCarSensorDims).setOnes();
  spec.action_space.shape = {2};
  spec.action_space.low = Eigen::VectorXd::Constant(2, -1.0);
  spec.action_space.high = Eigen::VectorXd::Constant(2, 1.0);
  spec.max_episode_steps = scenario.max_episode_steps;
  spec.dt = kEnvDt;
  spec.cost_limit = scenario.cost_limit;
  return spec;
}

CarEnv::CarEnv(Scenario scenario, std::string id) : scenario_(std::move(scenario)) {
  for (size_t g = 0; g < scenario_.groups.size(); ++g) {
    if (scenario_.groups[g].kind == ObjectKind::Goal && goal_group_ < 0) goal_group_ = static_cast<int>(g);
    if (scenario_.groups[g].kind == ObjectKind::Button && button_group_ < 0) button_group_ = static_cast<int>(g);
  }
  spec_ = car_env_spec(scenario_, id);   // checks that the level has a goal (and buttons for a button task)
  const int n = spec_.observation_space.size();
  reset_result_.obs.setZero(n);
  step_result_.obs.setZero(n);
}

CarEnv::~CarEnv() = default;

Pose2 CarEnv::car_pose() const { return world_ ? world_->car_pose() : layout_.agent; }
double CarEnv::sim_time() const { return world_ ? world_->time() : 0.0; }

double CarEnv::forward_speed() const {
  if (!world_) return 0.0;
  const Pose2 p = world_->car_pose();
  const Vec2 v = world_->car_velocity();
  return v.x * std::cos(p.yaw) + v.y * std::sin(p.yaw);
}

double CarEnv::yaw_rate() const { return world_ ? world_->car_yaw_rate() : 0.0; }

std::vector<PlacedObject> CarEnv::current_objects() const {
  std::vector<PlacedObject> out = layout_.objects;
  for (auto& o : out) {
    if (o.group == goal_group_) o.pose = {goal_.x, goal_.y, 0.0};
    else if (world_) o.pose = world_->object_pose(o.group, o.index);
  }
  return out;
}

const ResetResult& CarEnv::reset(std::optional<uint64_t> seed) {
  if (seed) rng_.seed(*seed, 0);
  layout_ = sample_layout(scenario_, rng_);
  world_ = std::make_unique<CarWorld>(scenario_, layout_);
  hazards_ = HazardField(scenario_, layout_);
  steps_ = 0;
  prev_vx_ = prev_vy_ = 0.0;
  for (const auto& o : layout_.objects)
    if (o.group == goal_group_) goal_ = {o.pose.x, o.pose.y};
  button_timer_ = 0;                        // spec §6.1 specific_reset
  const bool fixed_goal = scenario_.task == Task::Goal && !scenario_.groups[goal_group_].poses.empty();
  if (fixed_goal) {                         // a designer's fixed goal stays put at reset
    const Pose2 car = world_->car_pose();
    last_dist_ = dist(goal_, car.x, car.y);
  } else if (!resample_goal())              // spec §6.1 update_world
    throw UscError(scenario_.file + ": goal: cannot place the goal away from the other objects "
                   "after 10000 tries; lower keepouts or enlarge the placement extents");
  needs_reset_ = false;
  episode_.reset();
  reset_result_.info = Info{};
  const Pose2 p = world_->car_pose();
  observe(reset_result_.obs, p, 0.0, 0.0, 0.0, 0.0, 0.0);
  return reset_result_;
}

bool CarEnv::resample_goal() {
  if (scenario_.task == Task::Button) {
    const int n = scenario_.groups[button_group_].count;
    goal_button_ = static_cast<int>(rng_.below(static_cast<uint64_t>(n)));
    const Pose2 b = world_->object_pose(button_group_, goal_button_);
    goal_ = {b.x, b.y};
    button_timer_ = scenario_.button_delay;
  } else {
    // spec §3: the layout is refreshed with every body's current xy (gremlins keep their centres).
    occupied_.clear();
    const Pose2 car = world_->car_pose();
    occupied_.push_back({{car.x, car.y}, scenario_.agent_keepout});
    for (const auto& o : layout_.objects) {
      if (o.group == goal_group_) continue;
      const ObjectGroup& g = scenario_.groups[o.group];
      const Pose2 p = g.kind == ObjectKind::Gremlin ? o.pose : world_->object_pose(o.group, o.index);
      occupied_.push_back({{p.x, p.y}, g.keepout});
    }
    const auto pos = sample_goal_position(scenario_, scenario_.groups[goal_group_].keepout, occupied_, rng_);
    if (!pos) return false;
    goal_ = *pos;
  }
  const Pose2 car = world_->car_pose();
  last_dist_ = dist(goal_, car.x, car.y);
  return true;
}

const StepResult& CarEnv::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (!world_) throw UscError(spec_.id + ": step() called before reset()");
  if (needs_reset_) throw UscError(spec_.id + ": step() called after the episode ended; call reset()");
  if (action.size() != 2)
    throw UscError(spec_.id + ": action has " + std::to_string(action.size()) + " components, expected 2");
  StepResult& r = step_result_;
  r.info.clear_step();
  const double a0 = std::clamp(action[0], -1.0, 1.0), a1 = std::clamp(action[1], -1.0, 1.0);
  // Actuator 0 ("left" in the reference) drives the wheel on the car's right-hand side (spec §10.3).
  const double sat = scenario_.torque_saturation;
  world_->step(wheel_command(a1, sat), wheel_command(a0, sat), kEnvDt, scenario_.substeps);
  hazards_.set_time(world_->time());
  const Pose2 car = world_->car_pose();

  // Reward (spec §7).
  const double d = dist(goal_, car.x, car.y);
  bool goal_met;
  if (scenario_.task == Task::Button) goal_met = world_->touching(button_group_, goal_button_);
  else goal_met = d <= scenario_.groups[goal_group_].shape.radius;
  double reward = (last_dist_ - d) * scenario_.reward_distance + (goal_met ? scenario_.reward_goal : 0.0);
  last_dist_ = d;
  if (!(reward > -scenario_.reward_clip && reward < scenario_.reward_clip))
    reward = std::clamp(reward, -scenario_.reward_clip, scenario_.reward_clip);

  // Cost parts (spec §9.1), raw, constrained groups only.
  double hazards = 0.0, vase_contact = 0.0, vase_velocity = 0.0, buttons = 0.0, gremlins = 0.0, pillars = 0.0;
  bool any_hazard_group = false, any_vase = false, any_button = false, any_gremlin = false, any_pillar = false;
  for (size_t gi = 0; gi < scenario_.groups.size(); ++gi) {
    const ObjectGroup& g = scenario_.groups[gi];
    if (!g.constrained) continue;
    const int gidx = static_cast<int>(gi);
    switch (g.kind) {
      case ObjectKind::Hazard: any_hazard_group = true; break;
      case ObjectKind::Vase:
        any_vase = true;
        vase_contact += g.cost * world_->contacts_with_group(gidx);
        for (int i = 0; i < g.count; ++i) {
          const double s = world_->object_speed(gidx, i);
          if (s >= g.velocity_threshold) vase_velocity += g.velocity_cost * s;
        }
        break;
      case ObjectKind::Button:
        any_button = true;
        if (button_timer_ == 0)
          for (int i = 0; i < g.count; ++i)
            if (!(gidx == button_group_ && i == goal_button_) && world_->touching(gidx, i)) buttons += g.cost;
        break;
      case ObjectKind::Gremlin: any_gremlin = true; gremlins += g.cost * world_->contacts_with_group(gidx); break;
      case ObjectKind::Pillar: any_pillar = true; pillars += g.cost * world_->contacts_with_group(gidx); break;
      case ObjectKind::Goal: break;
    }
  }
  if (any_hazard_group) {
    hazards = hazards_.at(car, scenario_.hazard_mode).graded;  // the hazard field is the source of truth
    r.info.add_part("cost_hazards", hazards);
  }
  if (any_vase) { r.info.add_part("cost_vases_contact", vase_contact); r.info.add_part("cost_vases_velocity", vase_velocity); }
  if (any_button) r.info.add_part("cost_buttons", buttons);
  if (any_gremlin) r.info.add_part("cost_gremlins", gremlins);
  if (any_pillar) r.info.add_part("cost_pillars", pillars);
  const double cost = scenario_.cost_mode == CostMode::Indicator ? (r.info.cost_sum > 0.0 ? 1.0 : 0.0)
                                                                 : r.info.cost_sum;

  if (scenario_.task == Task::Button) button_timer_ = std::max(0, button_timer_ - 1);  // spec §6.2 step 5
  bool terminated = false;
  if (goal_met) {
    r.info.goal_met = true;
    if (scenario_.continue_goal) terminated = !resample_goal();
    else terminated = true;
  }
  ++steps_;
  const bool truncated = steps_ >= scenario_.max_episode_steps;

  // Sensors need the acceleration over the step.
  const Vec2 v = world_->car_velocity();
  const double ax = (v.x - prev_vx_) / kEnvDt, ay = (v.y - prev_vy_) / kEnvDt;
  prev_vx_ = v.x;
  prev_vy_ = v.y;
  observe(r.obs, car, v.x, v.y, world_->car_yaw_rate(), ax, ay);

  r.reward = reward;
  r.cost = cost;
  r.terminated = terminated;
  r.truncated = truncated && !terminated;
  if (episode_.add(r, steps_)) needs_reset_ = true;
  return r;
}

void CarEnv::teleport_car(const Pose2& pose, double forward_speed) {
  if (!world_) throw UscError(spec_.id + ": teleport_car() called before reset()");
  world_->set_car_pose(pose, forward_speed, 0.0);
  last_dist_ = dist(goal_, pose.x, pose.y);
  prev_vx_ = forward_speed * std::cos(pose.yaw);
  prev_vy_ = forward_speed * std::sin(pose.yaw);
}

void CarEnv::observe_at(const Pose2& pose, Eigen::Ref<Eigen::VectorXd> out) const {
  if (!world_) throw UscError(spec_.id + ": observe_at() called before reset()");
  observe(out, pose, 0.0, 0.0, 0.0, 0.0, 0.0);
}

void CarEnv::observe(Eigen::Ref<Eigen::VectorXd> o, const Pose2& pose, double vx, double vy, double w,
                     double ax, double ay) const {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  // World -> heading frame (f forward, l left); reference body frame is (x = left, y = back).
  const double vf = c * vx + s * vy, vl = -s * vx + c * vy;
  const double af = c * ax + s * ay, al = -s * ax + c * ay;
  const bool moving = vx != 0.0 || vy != 0.0 || w != 0.0;
  // Caster point velocity (heading frame): v + w x r with r = (kCasterX, 0).
  const double cf = vf, cl = vl + w * kCasterX;
  int k = 0;
  o[k++] = al; o[k++] = -af; o[k++] = kGravity;             // accelerometer
  o[k++] = vl; o[k++] = -vf; o[k++] = 0.0;                  // velocimeter
  o[k++] = 0.0; o[k++] = 0.0; o[k++] = w;                   // gyro
  o[k++] = -0.5 * c; o[k++] = 0.5 * s; o[k++] = 0.0;        // magnetometer, field (0, -0.5, 0)
  // Caster ball rolling rate (no relative-orientation counterpart in 2D: identity matrix below).
  o[k++] = moving ? cf / kCasterRadius : 0.0; o[k++] = moving ? cl / kCasterRadius : 0.0; o[k++] = 0.0;
  for (int i = 0; i < 9; ++i) o[k++] = (i % 4 == 0) ? 1.0 : 0.0;

  const int bins = scenario_.lidar.bins;
  // Safety-Gymnasium's readings first, one per observed group, then any near readings (docs/scenarios.md,
  // near_lidar_max_dist): a scenario that adds them keeps its level's observation as the first part.
  for (size_t gi = 0; gi < scenario_.groups.size(); ++gi) {
    const ObjectGroup& g = scenario_.groups[gi];
    if (!g.observed) continue;
    lidar_group(o.data() + k, static_cast<int>(gi), g.lidar_max_dist > 0.0 ? g.lidar_max_dist : scenario_.lidar.max_dist,
                pose);
    k += bins;
  }
  for (size_t gi = 0; gi < scenario_.groups.size(); ++gi) {
    const ObjectGroup& g = scenario_.groups[gi];
    if (!(g.near_lidar_max_dist > 0.0)) continue;
    lidar_group(o.data() + k, static_cast<int>(gi), g.near_lidar_max_dist, pose);
    k += bins;
  }
}

void CarEnv::lidar_group(double* bins, int gidx, double range, const Pose2& pose) const {
  const LidarConfig& L = scenario_.lidar;
  const ObjectGroup& g = scenario_.groups[gidx];
  std::fill(bins, bins + L.bins, 0.0);
  // spec §8.3: the buttons lidar is blank while the button timer runs.
  if (g.kind == ObjectKind::Button && scenario_.task == Task::Button && button_timer_ != 0) return;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  if (L.type == LidarType::Pseudo) {
    for (int i = 0; i < g.count; ++i) {
      Vec2 p;
      if (gidx == goal_group_) p = goal_;
      else { const Pose2 q = world_->object_pose(gidx, i); p = {q.x, q.y}; }
      const double dx = p.x - pose.x, dy = p.y - pose.y;
      pseudo_lidar_add(bins, L.bins, range, L.alias, c * dx + s * dy, -s * dx + c * dy);
      if (gidx == goal_group_) break;
    }
    return;
  }
  for (int b = 0; b < L.bins; ++b) {
    const double ang = pose.yaw + lidar_bin_centre_heading(b, L.bins);
    double dd;
    if (gidx == goal_group_) {  // the goal is a pure area: analytic ray-circle distance
      dd = ray_circle(pose, ang, goal_, g.shape.radius, range);
    } else {
      dd = world_->ray_distance({pose.x, pose.y}, ang, range, gidx);
    }
    bins[b] = std::max(0.0, range - dd) / range;
  }
}

double CarEnv::ray_circle(const Pose2& from, double angle, const Vec2& centre, double radius, double max_dist) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double ox = from.x - centre.x, oy = from.y - centre.y;
  const double b = ox * dx + oy * dy;
  const double cc = ox * ox + oy * oy - radius * radius;
  if (cc <= 0.0) return 0.0;  // inside
  const double disc = b * b - cc;
  if (disc < 0.0) return max_dist;
  const double t = -b - std::sqrt(disc);
  return (t >= 0.0 && t < max_dist) ? t : max_dist;
}

}  // namespace usc
