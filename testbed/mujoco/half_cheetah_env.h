#pragma once
// HalfCheetahVelocity: Gymnasium's HalfCheetah (v4 semantics) with Safety-Gymnasium's velocity
// cost (SafetyHalfCheetahVelocity-v1), on our own MJCF models/half_cheetah.xml.
// Facts: shared/reference/mujoco_envs.md §1-2. Choices where the reference left room: docs/mujoco.md.
#include <Eigen/Core>

#include <optional>
#include <string>

#include "common/rng.h"
#include "testbed/core/env.h"
#include "testbed/mujoco/mujoco_model.h"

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

class HalfCheetahEnv : public Env {
 public:
  static constexpr const char* kId = "HalfCheetahVelocity";
  static constexpr const char* kModelFile = "half_cheetah.xml";
  static constexpr double kCostLimit = 0.1;   // the paper's chi (Table 1)

  // Uses the shared model from the model directory (mujoco_model_dir()).
  explicit HalfCheetahEnv(HalfCheetahOptions options = {});
  // Uses the given model (must have the half-cheetah's sizes: nq 9, nv 9, nu 6).
  HalfCheetahEnv(ModelPtr model, HalfCheetahOptions options = {}, std::string source = "model");

  const EnvSpec& spec() const override { return spec_; }
  const ResetResult& reset(std::optional<uint64_t> seed = std::nullopt) override;
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& action) override;

  // Overwrites the simulation state (qpos 9, qvel 9) after a reset; the next step starts from it.
  // For tests and tools (e.g. driving the cheetah above the speed threshold).
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& qpos, const Eigen::Ref<const Eigen::VectorXd>& qvel);
  const mjModel_* model() const { return model_.get(); }
  const mjData_* data() const { return data_.get(); }
  const HalfCheetahOptions& options() const { return options_; }
  double x_position() const;
  double last_x_velocity() const { return last_vx_; }  // finite difference of the last step
  int steps() const { return steps_; }

 private:
  void observe(Eigen::VectorXd& out) const;

  HalfCheetahOptions options_;
  ModelPtr model_;
  DataPtr data_;
  EnvSpec spec_;
  Rng rng_;
  double env_dt_ = 0.05;
  int steps_ = 0;
  bool needs_reset_ = true;
  int unstable_at_reset_ = 0;
  double last_vx_ = 0.0;
  EpisodeTally episode_;
  Eigen::Matrix<double, 6, 1> act_;
  ResetResult reset_result_;
  StepResult step_result_;
};

}  // namespace usc
