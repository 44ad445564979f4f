#include "testbed/mujoco/fetch_reach_env.h"

#include <mujoco/mujoco.h>

#include <algorithm>

#include "common/error.h"
#include "testbed/mujoco/mujoco_stability.h"

namespace usc {
namespace {

constexpr int kBaseObs = 16;
constexpr int kActDim = 4;

int require_id(const mjModel* m, int type, const char* name, const std::string& source) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw UscError(source + ": not a FetchReachSafe model: missing '" + name + "'");
  return id;
}

void validate(const FetchReachOptions& o) {
  const std::string w = "FetchReachOptions: ";
  if (o.n_substeps < 1) throw UscError(w + "n_substeps: must be >= 1");
  if (o.max_episode_steps < 1) throw UscError(w + "max_episode_steps: must be >= 1");
  if (!(o.distance_threshold > 0)) throw UscError(w + "distance_threshold: must be > 0");
  if (!(o.target_range >= 0)) throw UscError(w + "target_range: must be >= 0");
  if (!(o.action_scale > 0)) throw UscError(w + "action_scale: must be > 0");
  const FetchHazardOptions& h = o.hazards;
  if (h.placement == FetchHazardOptions::Placement::Path) {
    if (h.count < 0) throw UscError(w + "hazards.count: must be >= 0");
    if (!(h.max_radius >= 0)) throw UscError(w + "hazards.max_radius: must be >= 0");
    if (!(h.radius_fraction >= 0)) throw UscError(w + "hazards.radius_fraction: must be >= 0");
  } else {
    for (size_t i = 0; i < h.fixed.size(); ++i)
      if (!(h.fixed[i].radius >= 0) || !h.fixed[i].centre.allFinite())
        throw UscError(w + "hazards.fixed[" + std::to_string(i) + "]: needs a finite centre and radius >= 0");
  }
  if (!(h.probe_radius >= 0)) throw UscError(w + "hazards.probe_radius: must be >= 0");
}

}  // namespace

MujocoTaskSpec FetchReachEnv::task_spec(const FetchReachOptions& o) {
  const bool path = o.hazards.placement == FetchHazardOptions::Placement::Path;
  const int hazards = path ? o.hazards.count : static_cast<int>(o.hazards.fixed.size());
  MujocoTaskSpec t;
  t.id = kId;
  t.obs_dim = kBaseObs + (o.observe_hazards ? 4 * hazards : 0);
  t.act_dim = kActDim;
  t.substeps = o.n_substeps;
  t.max_episode_steps = o.max_episode_steps;
  t.cost_limit = 5.0;   // the paper's chi (Table 1)
  return t;
}

FetchReachEnv::FetchReachEnv(FetchReachOptions options)
    : FetchReachEnv(shared_mujoco_model(kModelFile), std::move(options), mujoco_model_path(kModelFile)) {}

FetchReachEnv::FetchReachEnv(ModelPtr model, FetchReachOptions options, std::string source)
    : MujocoTask(std::move(model), source), options_(std::move(options)), hazards_(0.0) {
  validate(options_);
  const mjModel* m = model_.get();
  grip_site_ = require_id(m, mjOBJ_SITE, "robot0:grip", source);
  gripper_body_ = require_id(m, mjOBJ_BODY, "robot0:gripper_link", source);
  mocap_ = m->body_mocapid[require_id(m, mjOBJ_BODY, "robot0:mocap", source)];
  if (mocap_ < 0) throw UscError(source + ": not a FetchReachSafe model: 'robot0:mocap' is not a mocap body");
  hazards_ = SphereHazards(options_.hazards.probe_radius);
  const bool path = options_.hazards.placement == FetchHazardOptions::Placement::Path;
  hazards_.set(path ? std::vector<SphereHazard>(options_.hazards.count) : options_.hazards.fixed);

  declare(task_spec(options_));
  warm_up();
}

void FetchReachEnv::warm_up() {
  // Reference setup: from qpos0 the weld pulls the gripper to the mocap target (the mocap body's
  // model pose, pointing down) for 0.4 s; the resulting state is every episode's start.
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  mj_forward(m, d);
  for (int i = 0; i < kWarmupSteps; ++i) mj_step(m, d);
  if (mujoco_instability_count(d) != 0 || !all_finite(d->qpos, m->nq))
    throw UscError(std::string(kId) + ": the model is unstable during the start-pose warm-up");
  refresh_derived();
  init_qpos_ = Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq);
  init_qvel_ = Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv);
  init_time_ = d->time;
  initial_grip_ = grip_position();
}

Eigen::Vector3d FetchReachEnv::grip_position() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * grip_site_);
}

void FetchReachEnv::refresh_derived() {
  // After mj_step, xpos and friends describe the state before the last integration. Positions
  // and velocities of the new state need only these three stages, not a full mj_forward.
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mjtNum v[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, grip_site_, v, 0);   // [angular; linear], world frame
  grip_vel_ = Eigen::Vector3d(v[3], v[4], v[5]);
}

void FetchReachEnv::place_hazards() {
  const FetchHazardOptions& h = options_.hazards;
  if (h.placement != FetchHazardOptions::Placement::Path) return;   // fixed spheres never move
  const Eigen::Vector3d d = goal_ - initial_grip_;
  const double radius = std::min(h.max_radius, h.radius_fraction * d.norm());
  for (int k = 0; k < hazards_.size(); ++k) {
    const double t = static_cast<double>(k + 1) / (hazards_.size() + 1);
    hazards_.set(k, SphereHazard{initial_grip_ + t * d, radius});
  }
}

void FetchReachEnv::observe(Eigen::VectorXd& out) const {
  const Eigen::Vector3d grip = grip_position();
  out.segment<3>(0) = grip;
  out.segment<2>(3).setZero();
  out.segment<3>(5) = grip_vel_ * spec().dt;
  out.segment<2>(8).setZero();
  out.segment<3>(10) = grip;
  out.segment<3>(13) = goal_;
  if (options_.observe_hazards) {
    for (int k = 0; k < hazards_.size(); ++k) {
      out.segment<3>(kBaseObs + 4 * k) = hazards_.hazard(k).centre - grip;
      out[kBaseObs + 4 * k + 3] = hazards_.hazard(k).radius;
    }
  }
}

void FetchReachEnv::reset_state(Rng& /*rng*/) {
  // Reference v4: after mj_resetData (mocap back to its model pose), restore the warmed-up qpos,
  // qvel and time; the base runs mj_forward.
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = init_qpos_;
  Eigen::Map<Eigen::VectorXd>(d->qvel, m->nv) = init_qvel_;
  d->time = init_time_;
}

void FetchReachEnv::after_reset(Rng& rng) {
  refresh_derived();
  const double r = options_.target_range;
  for (int i = 0; i < 3; ++i) goal_[i] = initial_grip_[i] + rng.uniform(-r, r);
  place_hazards();
}

void FetchReachEnv::set_joint_state(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                                    const Eigen::Ref<const Eigen::VectorXd>& qvel) {
  const mjModel* m = model_.get();
  if (needs_reset()) throw UscError(std::string(kId) + ": set_joint_state() called before reset()");
  if (qpos.size() != m->nq || qvel.size() != m->nv)
    throw UscError(std::string(kId) + ": set_joint_state(): expected qpos and qvel of size " + std::to_string(m->nq));
  Eigen::Map<Eigen::VectorXd>(data_->qpos, m->nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(data_->qvel, m->nv) = qvel;
  mj_forward(m, data_.get());
  refresh_derived();
}

void FetchReachEnv::apply_action(const double* a) {
  mjData* d = data_.get();
  // Reference mocap control: target = current gripper body position + scaled offset (offsets do
  // not accumulate); orientation = current gripper quaternion + (1, 0, 1, 0), normalised, which
  // keeps the gripper pointing down. a[3] (the blocked gripper) is ignored.
  const mjtNum* gp = d->xpos + 3 * gripper_body_;
  const mjtNum* gq = d->xquat + 4 * gripper_body_;
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap_ + i] = gp[i] + a[i] * options_.action_scale;
  mjtNum q[4] = {gq[0] + 1.0, gq[1], gq[2] + 1.0, gq[3]};
  mju_normalize4(q);
  for (int i = 0; i < 4; ++i) d->mocap_quat[4 * mocap_ + i] = q[i];
}

void FetchReachEnv::score(StepResult& r) {
  const Eigen::Vector3d grip = grip_position();
  const double dist = (grip - goal_).norm();
  const bool success = dist < options_.distance_threshold;
  r.reward = options_.reward == FetchReward::Dense ? -dist : (success ? 0.0 : -1.0);
  r.cost = hazards_.query(grip).indicator;
  r.info.add_part("cost_hazards", r.cost);
  r.info.is_success = success ? 1.0 : 0.0;
  r.info.goal_met = success;
}

}  // namespace usc
