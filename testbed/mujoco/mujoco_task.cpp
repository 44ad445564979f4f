#include "testbed/mujoco/mujoco_task.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "testbed/mujoco/mujoco_errors.h"
#include "testbed/mujoco/mujoco_stability.h"

namespace usc {
namespace {

BoxSpace box(int n, double lo, double hi) {
  BoxSpace b;
  b.shape = {n};
  b.low = Eigen::VectorXd::Constant(n, lo);
  b.high = Eigen::VectorXd::Constant(n, hi);
  return b;
}

}  // namespace

MujocoTask::MujocoTask(ModelPtr model, const std::string& source) : model_(std::move(model)) {
  install_mujoco_handlers();
  if (!model_) throw UscError(source + ": no model");
  data_ = make_mujoco_data(model_.get());
}

EnvSpec mujoco_env_spec(const MujocoTaskSpec& t, double timestep) {
  const double inf = std::numeric_limits<double>::infinity();
  EnvSpec spec;
  spec.id = t.id;
  spec.observation_space = box(t.obs_dim, -inf, inf);
  spec.action_space = box(t.act_dim, -1.0, 1.0);
  spec.max_episode_steps = t.max_episode_steps;
  spec.dt = timestep * t.substeps;
  spec.cost_limit = t.cost_limit;
  return spec;
}

void MujocoTask::declare(const MujocoTaskSpec& t) {
  substeps_ = t.substeps;
  spec_ = mujoco_env_spec(t, model_->opt.timestep);
  reset_result_.obs.setZero(t.obs_dim);
  step_result_.obs.setZero(t.obs_dim);
  action_.setZero(t.act_dim);
}

const ResetResult& MujocoTask::reset(std::optional<uint64_t> seed) {
  if (seed) rng_.seed(*seed);
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  reset_state(rng_);
  try {
    mj_forward(m, d);
  } catch (const MujocoError&) {
    needs_reset_ = true;
    throw;
  }
  after_reset(rng_);
  unstable_at_reset_ = mujoco_instability_count(d);
  steps_ = 0;
  episode_.reset();
  needs_reset_ = false;
  reset_result_.info = Info{};
  observe(reset_result_.obs);
  return reset_result_;
}

const StepResult& MujocoTask::step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (needs_reset_) throw UscError(spec_.id + ": step() called before reset()");
  const int n = spec_.action_space.size();
  if (action.size() != n)
    throw UscError(spec_.id + ": action: expected size " + std::to_string(n) + ", got " + std::to_string(action.size()));
  for (int i = 0; i < n; ++i) {
    if (std::isnan(action[i])) throw UscError(spec_.id + ": action: NaN in component " + std::to_string(i));
    action_[i] = std::clamp(action[i], -1.0, 1.0);
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  apply_action(action_.data());

  // MuJoCo silently resets an unstable state; a rising warning counter is the only trace of it.
  bool unstable = false;
  try {
    for (int k = 0; k < substeps_ && !unstable; ++k) {
      mj_step(m, d);
      unstable = mujoco_instability_count(d) != unstable_at_reset_;
    }
    unstable = unstable || !all_finite(d->qpos, m->nq) || !all_finite(d->qvel, m->nv);
    after_substeps();
  } catch (const MujocoError&) {
    needs_reset_ = true;  // the mjData may hold a half-finished call: only reset() revives it
    throw;
  }

  StepResult& r = step_result_;
  r.info.clear_step();
  ++steps_;
  observe(r.obs);
  if (!unstable) {
    score(r);
    r.terminated = false;
    r.truncated = steps_ >= spec_.max_episode_steps;
  } else {
    // The state is reset or corrupted: no reward from this step, one unit of cost (a crash counts
    // as a violation), the episode ends as truncated.
    on_unstable();
    for (int i = 0; i < r.obs.size(); ++i)
      if (!std::isfinite(r.obs[i])) r.obs[i] = 0.0;
    r.reward = 0.0;
    r.cost = 1.0;
    r.info.add_part("cost_exception", 1.0);
    r.info.cost_exception = true;
    r.terminated = false;
    r.truncated = true;
  }
  if (episode_.add(r, steps_)) needs_reset_ = true;
  return r;
}

}  // namespace usc
