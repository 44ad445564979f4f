#pragma once
// HalfCheetahVelocity: Gymnasium's HalfCheetah (v4 semantics) with Safety-Gymnasium's velocity
// cost (SafetyHalfCheetahVelocity-v1), on our own MJCF models/half_cheetah.xml.
// Facts: shared/reference/mujoco_envs.md §1-2. Choices where the reference left room: docs/mujoco.md.
#include <Eigen/Core>

#include <string>

#include "testbed/mujoco/mujoco_task.h"

namespace usc {

struct HalfCheetahOptions {
  double velocity_threshold = 3.2096;   // cost 1 when the x-velocity is strictly above (v1)
  double forward_reward_weight = 1.0;
  double ctrl_cost_weight = 0.1;        // on the clipped action
  double reset_noise_scale = 0.1;
  int frame_skip = 5;                   // 5 x 0.01 s = 0.05 s per env step
  int max_episode_steps = 1000;
  bool exclude_current_positions = true;  // obs 17; false: 18 (rootx first)
};

class HalfCheetahEnv : public MujocoTask {
 public:
  static constexpr const char* kId = "HalfCheetahVelocity";
  static constexpr const char* kModelFile = "half_cheetah.xml";
  // The task's spec: sizes, substeps, episode length and the cost limit (the paper's chi, 0.1).
  static MujocoTaskSpec task_spec(const HalfCheetahOptions& options);

  // Uses the shared model from the model directory (mujoco_model_dir()).
  explicit HalfCheetahEnv(HalfCheetahOptions options = {});
  // Uses the given model (must have the half-cheetah's sizes: nq 9, nv 9, nu 6).
  HalfCheetahEnv(ModelPtr model, HalfCheetahOptions options = {}, std::string source = "model");

  // Overwrites the simulation state (qpos 9, qvel 9) after a reset; the next step starts from it.
  // For tests and tools (e.g. driving the cheetah above the speed threshold).
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& qpos, const Eigen::Ref<const Eigen::VectorXd>& qvel);
  const HalfCheetahOptions& options() const { return options_; }
  double x_position() const;
  double last_x_velocity() const { return last_vx_; }  // finite difference of the last step

 private:
  void reset_state(Rng& rng) override;
  void apply_action(const double* a) override;
  void score(StepResult& r) override;
  void on_unstable() override { last_vx_ = 0.0; }
  void observe(Eigen::VectorXd& out) const override;

  HalfCheetahOptions options_;
  double x_before_ = 0.0;   // root x at the start of the current step
  double last_vx_ = 0.0;
  Eigen::Matrix<double, 6, 1> act_;
};

}  // namespace usc
