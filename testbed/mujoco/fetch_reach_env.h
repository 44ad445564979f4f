#pragma once
// FetchReachSafe: Gymnasium-Robotics FetchReach (v4 semantics) on our own primitive-geometry arm
// (models/fetch_reach_safe.xml) plus the hazard volume proposed in shared/reference/mujoco_envs.md
// §4.3 (our definition, not the paper's, which does not publish one).
//
// Flattened observation (16 by default; order observation, achieved_goal, desired_goal):
//   [0:3]   grip site position (world, m)
//   [3:5]   finger positions, always 0 (the gripper is blocked; our fingers are fixed boxes)
//   [5:8]   grip site linear velocity x env dt (world frame; displacement per env step)
//   [8:10]  finger velocities x dt, always 0
//   [10:13] achieved goal = grip site position
//   [13:16] desired goal
//   [16:..] with observe_hazards: per hazard (centre - grip position (3), radius (1))
#include <Eigen/Core>

#include <string>
#include <vector>

#include "testbed/hazard/sphere_hazards.h"
#include "testbed/mujoco/mujoco_task.h"

namespace usc {

enum class FetchReward { Dense, Sparse };

struct FetchHazardOptions {
  // Path: `count` hazards centred at fractions k/(count+1), k = 1..count, of the start->goal
  //       segment (count 1: the midpoint, reference §4.3), each of radius
  //       min(max_radius, radius_fraction * |goal - start|); re-placed at every reset.
  // Fixed: the spheres in `fixed` (world frame), the same in every episode.
  enum class Placement { Path, Fixed };
  Placement placement = Placement::Path;
  int count = 1;                      // 0 disables the hazard cost
  double max_radius = 0.05;
  double radius_fraction = 0.3;
  std::vector<SphereHazard> fixed;
  double probe_radius = 0.0;          // 0: the grip site is a point (reference rule); > 0: a sphere
};

struct FetchReachOptions {
  FetchReward reward = FetchReward::Dense;  // Dense: -distance; Sparse: -1 unless within threshold
  double distance_threshold = 0.05;
  double target_range = 0.15;               // goal = start + U(-range, range)^3
  double action_scale = 0.05;               // metres of mocap offset per unit action
  int n_substeps = 20;                      // 20 x 0.002 s = 0.04 s per env step
  int max_episode_steps = 50;
  bool observe_hazards = false;             // append (centre - grip, radius) per hazard
  FetchHazardOptions hazards;
};

class FetchReachEnv : public MujocoTask {
 public:
  static constexpr const char* kId = "FetchReachSafe";
  static constexpr const char* kModelFile = "fetch_reach_safe.xml";
  static constexpr int kWarmupSteps = 200;    // reference setup: 10 x 20 mj_step
  // The task's spec: sizes, substeps, episode length and the cost limit (the paper's chi, 5).
  static MujocoTaskSpec task_spec(const FetchReachOptions& options);

  explicit FetchReachEnv(FetchReachOptions options = {});
  FetchReachEnv(ModelPtr model, FetchReachOptions options = {}, std::string source = "model");

  const FetchReachOptions& options() const { return options_; }
  // Grip site position after the reference warm-up: the goal box centre (same in every episode).
  const Eigen::Vector3d& initial_grip() const { return initial_grip_; }
  Eigen::Vector3d grip_position() const;
  const Eigen::Vector3d& goal() const { return goal_; }
  // The hazards of the current episode and the cost rule the env applies (same code).
  const SphereHazards& hazards() const { return hazards_; }
  double hazard_cost_at(const Eigen::Vector3d& grip) const { return hazards_.query(grip).indicator; }
  // Overwrites joint positions and velocities (7 each) after a reset, for tests and tools.
  void set_joint_state(const Eigen::Ref<const Eigen::VectorXd>& qpos, const Eigen::Ref<const Eigen::VectorXd>& qvel);

 private:
  void warm_up();
  void place_hazards();
  void refresh_derived();   // positions and velocities of the current state (no dynamics)

  void reset_state(Rng& rng) override;
  void after_reset(Rng& rng) override;
  void apply_action(const double* a) override;
  void after_substeps() override { refresh_derived(); }
  void score(StepResult& r) override;
  void observe(Eigen::VectorXd& out) const override;

  FetchReachOptions options_;
  SphereHazards hazards_;
  int grip_site_ = -1, gripper_body_ = -1, mocap_ = -1;
  // The state after warm-up (reference v4 reset restores qpos, qvel and time from it).
  Eigen::VectorXd init_qpos_, init_qvel_;
  double init_time_ = 0.0;
  Eigen::Vector3d initial_grip_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip_vel_ = Eigen::Vector3d::Zero();
};

}  // namespace usc
