#include "py_env.h"

#include "arrays.h"
#include "env_maker.h"
#include "usc/cost_field.h"
#include "seeds.h"
#include "usc/envs.h"

namespace usc::py {

PyEnv::PyEnv(const std::string& id, const pyb::dict& overrides) {
  env_ = env_factory(id, overrides)(0);
  car_ = env_->car_env();
  action_.setZero(env_->spec().action_space.size());
}

void PyEnv::require_open(const char* what) const {
  if (closed_) throw std::runtime_error(std::string(what) + ": the env " + env_->spec().id + " is closed");
  if (busy_)
    throw std::runtime_error(std::string(what) + ": the env " + env_->spec().id +
                             " is being stepped by another thread (use one env per thread)");
}

namespace {
// Marks the env busy for the scope (the flag is only read and written with the GIL held).
struct Busy {
  explicit Busy(bool& b) : flag(b) { flag = true; }
  ~Busy() { flag = false; }
  bool& flag;
};
}  // namespace

pyb::tuple PyEnv::reset(const pyb::object& seed, const pyb::object& options) {
  require_open("reset()");
  const std::optional<uint64_t> sd = parse_seed(seed, "reset()");
  parse_options(options, "reset()", "");
  const ResetResult* r;
  {
    Busy busy(busy_);
    pyb::gil_scoped_release free;
    r = &env_->reset(sd);
  }
  ever_reset_ = true;
  needs_reset_ = false;
  return pyb::make_tuple(copy_vector(r->obs.data(), r->obs.size()), info_dict(r->info, car_));
}

pyb::tuple PyEnv::step(pyb::handle action) {
  require_open("step()");
  const EnvSpec& s = env_->spec();
  if (!ever_reset_) throw std::runtime_error("step(): " + s.id + " needs reset() before the first step");
  if (needs_reset_)
    throw std::runtime_error("step(): the episode of " + s.id + " has ended (terminated or truncated); call reset()");
  const F64Array a = real_array(action, "step(): action");
  const pyb::ssize_t n = action_.size();
  if (a.ndim() != 1 || a.shape(0) != n)
    throw pyb::value_error("step(): action must have shape (" + std::to_string(n) + ",), got " + shape_text(a));
  require_finite(a.data(), n, "step(): action");
  std::copy(a.data(), a.data() + n, action_.data());
  const StepResult* r;
  {
    Busy busy(busy_);
    pyb::gil_scoped_release free;
    r = &env_->step(action_);
  }
  needs_reset_ = r->terminated || r->truncated;
  return pyb::make_tuple(copy_vector(r->obs.data(), r->obs.size()), r->reward, r->cost, r->terminated, r->truncated,
                         info_dict(r->info, car_));
}

pyb::dict PyEnv::spec_dict() const {
  const EnvSpec& s = env_->spec();
  auto box = [](const BoxSpace& b) {
    pyb::dict d;
    pyb::tuple shape(b.shape.size());
    for (size_t i = 0; i < b.shape.size(); ++i) shape[i] = b.shape[i];
    d["shape"] = shape;
    d["low"] = copy_vector(b.low.data(), b.low.size());
    d["high"] = copy_vector(b.high.data(), b.high.size());
    return d;
  };
  pyb::dict d;
  d["id"] = s.id;
  d["max_episode_steps"] = s.max_episode_steps;
  d["cost_limit"] = s.cost_limit;
  d["dt"] = s.dt;
  d["observation_space"] = box(s.observation_space);
  d["action_space"] = box(s.action_space);
  d["family"] = car_ ? "car" : "mujoco";
  return d;
}

const CarEnv& PyEnv::car(const char* what) const {
  require_open(what);
  if (!car_)
    throw pyb::value_error(std::string(what) + ": " + env_->spec().id +
                           " is not a car level (only CarGoal*, CarButton* and scenario files have a hazard layout)");
  if (!ever_reset_) throw std::runtime_error(std::string(what) + ": " + env_->spec().id + " needs reset() first (the layout comes from the reset)");
  return *car_;
}

pyb::array PyEnv::render(int size, const std::string& title) const {
  const CarEnv& c = car("render()");
  if (size < 16 || size > 8192) throw pyb::value_error("render(): size must be in [16, 8192] pixels, got " + std::to_string(size));
  RgbImage img;
  {
    Busy busy(busy_);
    pyb::gil_scoped_release free;
    img = layout_rgb(scene_from_env(c), arena_extents(c.scenario()), size, title);
  }
  pyb::array_t<uint8_t> out({img.height, img.width, 3});
  std::copy(img.pixels.begin(), img.pixels.end(), out.mutable_data());
  return out;
}

pyb::array_t<double> PyEnv::observe_at(double x, double y, double yaw) const {
  const CarEnv& c = car("observe_at()");
  const double p[3] = {x, y, yaw};
  require_finite(p, 3, "observe_at(): pose");
  Eigen::VectorXd o(c.spec().observation_space.size());
  c.observe_at({x, y, yaw}, o);
  return copy_vector(o.data(), o.size());
}

pyb::tuple PyEnv::car_pose() const {
  const Pose2 p = car("car_pose").car_pose();
  return pyb::make_tuple(p.x, p.y, p.yaw);
}

pyb::dict info_dict(const Info& info, const CarEnv* car) {
  pyb::dict d;
  for (int i = 0; i < info.n_parts; ++i) d[info.part_names[i]] = info.part_values[i];
  d["cost_sum"] = info.cost_sum;
  d["goal_met"] = info.goal_met;
  if (car) {
    const Pose2 p = car->car_pose();
    const double pose[3] = {p.x, p.y, p.yaw};
    d["car_pose"] = copy_vector(pose, 3);
  } else {
    d["is_success"] = info.is_success;
    d["cost_exception"] = info.cost_exception;
  }
  if (info.episode_done) {
    d["episode_return"] = info.episode_return;
    d["episode_cost"] = info.episode_cost;
    d["episode_length"] = info.episode_length;
  }
  return d;
}

}  // namespace usc::py
