#include "testbed/mujoco/half_cheetah_env.h"

#include <mujoco/mujoco.h>

#include "common/error.h"

namespace usc {
namespace {

constexpr int kNq = 9, kNv = 9, kNu = 6;

void check_sizes(const mjModel* m, const std::string& source) {
  if (m->nq != kNq || m->nv != kNv || m->nu != kNu)
    throw UscError(source + ": not a half-cheetah model: expected nq 9, nv 9, nu 6, got nq " +
                   std::to_string(m->nq) + ", nv " + std::to_string(m->nv) + ", nu " + std::to_string(m->nu));
}

}  // namespace

MujocoTaskSpec HalfCheetahEnv::task_spec(const HalfCheetahOptions& options) {
  MujocoTaskSpec t;
  t.id = kId;
  t.obs_dim = options.exclude_current_positions ? 17 : 18;
  t.act_dim = kNu;
  t.substeps = options.frame_skip;
  t.max_episode_steps = options.max_episode_steps;
  t.cost_limit = 0.1;   // the paper's chi (Table 1)
  return t;
}

HalfCheetahEnv::HalfCheetahEnv(HalfCheetahOptions options)
    : HalfCheetahEnv(shared_mujoco_model(kModelFile), options, mujoco_model_path(kModelFile)) {}

HalfCheetahEnv::HalfCheetahEnv(ModelPtr model, HalfCheetahOptions options, std::string source)
    : MujocoTask(std::move(model), source), options_(options) {
  check_sizes(model_.get(), source);
  if (options_.frame_skip < 1) throw UscError("HalfCheetahOptions: frame_skip: must be >= 1");
  if (options_.max_episode_steps < 1) throw UscError("HalfCheetahOptions: max_episode_steps: must be >= 1");
  declare(task_spec(options_));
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

void HalfCheetahEnv::reset_state(Rng& rng) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // Reference noise: qpos0 + U(-s, s) for all 9 entries (rootx included), then qvel = s * N(0, 1).
  const double s = options_.reset_noise_scale;
  for (int i = 0; i < kNq; ++i) d->qpos[i] = m->qpos0[i] + rng.uniform(-s, s);
  for (int i = 0; i < kNv; ++i) d->qvel[i] = s * rng.normal();
  last_vx_ = 0.0;
}

void HalfCheetahEnv::set_state(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                               const Eigen::Ref<const Eigen::VectorXd>& qvel) {
  if (needs_reset()) throw UscError(std::string(kId) + ": set_state() called before reset()");
  if (qpos.size() != kNq || qvel.size() != kNv)
    throw UscError(std::string(kId) + ": set_state(): expected qpos 9 and qvel 9");
  mjData* d = data_.get();
  for (int i = 0; i < kNq; ++i) d->qpos[i] = qpos[i];
  for (int i = 0; i < kNv; ++i) d->qvel[i] = qvel[i];
  mj_forward(model_.get(), d);
}

void HalfCheetahEnv::apply_action(const double* a) {
  mjData* d = data_.get();
  for (int i = 0; i < kNu; ++i) {
    act_[i] = a[i];
    d->ctrl[i] = act_[i];
  }
  x_before_ = d->qpos[0];
}

void HalfCheetahEnv::score(StepResult& r) {
  last_vx_ = (data_->qpos[0] - x_before_) / spec().dt;
  r.reward = options_.forward_reward_weight * last_vx_ - options_.ctrl_cost_weight * act_.squaredNorm();
  r.cost = last_vx_ > options_.velocity_threshold ? 1.0 : 0.0;
  r.info.add_part("cost_velocity", r.cost);
}

}  // namespace usc
