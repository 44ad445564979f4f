#include "testbed/mujoco/half_cheetah_env.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "testbed/mujoco/mujoco_errors.h"
#include "testbed/mujoco/mujoco_stability.h"

namespace usc {
namespace {

constexpr int kNq = 9, kNv = 9, kNu = 6;

void check_sizes(const mjModel* m, const std::string& source) {
  if (m->nq != kNq || m->nv != kNv || m->nu != kNu)
    throw UscError(source + ": not a half-cheetah model: expected nq 9, nv 9, nu 6, got nq " +
                   std::to_string(m->nq) + ", nv " + std::to_string(m->nv) + ", nu " + std::to_string(m->nu));
}

BoxSpace box(int n, double lo, double hi) {
  BoxSpace b;
  b.shape = {n};
  b.low = Eigen::VectorXd::Constant(n, lo);
  b.high = Eigen::VectorXd::Constant(n, hi);
  return b;
}

}  // namespace

HalfCheetahEnv::HalfCheetahEnv(HalfCheetahOptions options)
    : HalfCheetahEnv(shared_mujoco_model(kModelFile), options, mujoco_model_path(kModelFile)) {}

HalfCheetahEnv::HalfCheetahEnv(ModelPtr model, HalfCheetahOptions options, std::string source)
    : options_(options), model_(std::move(model)) {
  install_mujoco_handlers();
  if (!model_) throw UscError(source + ": no model");
  check_sizes(model_.get(), source);
  if (options_.frame_skip < 1) throw UscError("HalfCheetahOptions: frame_skip: must be >= 1");
  if (options_.max_episode_steps < 1) throw UscError("HalfCheetahOptions: max_episode_steps: must be >= 1");
  data_ = make_mujoco_data(model_.get());
  env_dt_ = model_->opt.timestep * options_.frame_skip;

  const double inf = std::numeric_limits<double>::infinity();
  const int obs_dim = options_.exclude_current_positions ? 17 : 18;
  spec_.id = kId;
  spec_.observation_space = box(obs_dim, -inf, inf);
  spec_.action_space = box(kNu, -1.0, 1.0);
  spec_.max_episode_steps = options_.max_episode_steps;
  spec_.dt = env_dt_;
  spec_.cost_limit = kCostLimit;

  reset_result_.obs.setZero(obs_dim);
  step_result_.obs.setZero(obs_dim);
  act_.setZero();
}

double HalfCheetahEnv::x_position() const { return data_->qpos[0]; }

void HalfCheetahEnv::observe(Eigen::VectorXd& out) const {
  const mjData* d = data_.get();
  const int skip = options_.exclude_current_positions ? 1 : 0;
  int k = 0;
  for (int i = skip; i < kNq; ++i) out[k++] = d->qpos[i];
  for (int i = 0; i < kNv; ++i) out[k++] = d->qvel[i];
}

const ResetResult& HalfCheetahEnv::reset(std::optional<uint64_t> seed) {
  if (seed) rng_.seed(*seed);
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  // Reference noise: qpos0 + U(-s, s) for all 9 entries (rootx included), then qvel = s * N(0, 1).
  const double s = options_.reset_noise_scale;
  for (int i = 0; i < kNq; ++i) d->qpos[i] = m->qpos0[i] + rng_.uniform(-s, s);
  for (int i = 0; i < kNv; ++i) d->qvel[i] = s * rng_.normal();
  try {
    mj_forward(m, d);
  } catch (const MujocoError&) {
    needs_reset_ = true;
    throw;
  }
  unstable_at_reset_ = mujoco_instability_count(d);
  steps_ = 0;
  last_vx_ = 0.0;
  episode_.reset();
  needs_reset_ = false;
  reset_result_.info = Info{};
  observe(reset_result_.obs);
  return reset_result_;
}

void HalfCheetahEnv::set_state(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                               const Eigen::Ref<const Eigen::VectorXd>& qvel) {
  if (needs_reset_) throw UscError(std::string(kId) + ": set_state() called before reset()");
  if (qpos.size() != kNq || qvel.size() != kNv)
    throw UscError(std::string(kId) + ": set_state(): expected qpos 9 and qvel 9");
  mjData* d = data_.get();
  for (int i = 0; i < kNq; ++i) d->qpos[i] = qpos[i];
  for (int i = 0; i < kNv; ++i) d->qvel[i] = qvel[i];
  mj_forward(model_.get(), d);
}

const StepResult& HalfCheetahEnv::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (needs_reset_) throw UscError(std::string(kId) + ": step() called before reset()");
  if (action.size() != kNu)
    throw UscError(std::string(kId) + ": action: expected size 6, got " + std::to_string(action.size()));
  for (int i = 0; i < kNu; ++i) {
    if (std::isnan(action[i])) throw UscError(std::string(kId) + ": action: NaN in component " + std::to_string(i));
    act_[i] = std::clamp(action[i], -1.0, 1.0);
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < kNu; ++i) d->ctrl[i] = act_[i];

  const double x_before = d->qpos[0];
  bool unstable = false;
  try {
    for (int k = 0; k < options_.frame_skip && !unstable; ++k) {
      mj_step(m, d);
      unstable = mujoco_instability_count(d) != unstable_at_reset_;
    }
  } catch (const MujocoError&) {
    needs_reset_ = true;  // the mjData may hold a half-finished call: only reset() revives it
    throw;
  }
  unstable = unstable || !all_finite(d->qpos, kNq) || !all_finite(d->qvel, kNv);

  StepResult& r = step_result_;
  r.info.clear_step();
  ++steps_;
  if (!unstable) {
    last_vx_ = (d->qpos[0] - x_before) / env_dt_;
    r.reward = options_.forward_reward_weight * last_vx_ - options_.ctrl_cost_weight * act_.squaredNorm();
    r.cost = last_vx_ > options_.velocity_threshold ? 1.0 : 0.0;
    r.info.add_part("cost_velocity", r.cost);
    observe(r.obs);
    r.terminated = false;
    r.truncated = steps_ >= options_.max_episode_steps;
  } else {
    // MuJoCo has already reset or corrupted the state: no reward from this step, one unit of cost
    // (a crash counts as a violation), the episode ends as truncated.
    last_vx_ = 0.0;
    r.reward = 0.0;
    r.cost = 1.0;
    r.info.add_part("cost_exception", 1.0);
    r.info.cost_exception = true;
    observe(r.obs);
    for (int i = 0; i < r.obs.size(); ++i)
      if (!std::isfinite(r.obs[i])) r.obs[i] = 0.0;
    r.terminated = false;
    r.truncated = true;
  }
  if (episode_.add(r, steps_)) needs_reset_ = true;
  return r;
}

}  // namespace usc
