#pragma once
// A Safety-Gymnasium car level on Box2D (spec: ../shared/reference/safety_gym_spec.md).
// Conventions: world x/y in metres, z up; Pose2::yaw is the car's heading (forward = (cos, sin)).
#include <memory>

#include "common/rng.h"
#include "testbed/hazard/hazard_field.h"
#include "scenarios/scenario.h"
#include "testbed/core/env.h"

namespace usc {

class CarWorld;  // the Box2D side (car_world.h)

// The car's sensor block, first in every observation before the lidar readings
// (spec §8.1: accelerometer, velocimeter, gyro, magnetometer, caster (3 + 9)).
constexpr int kCarSensorDims = 24;

// The observation size of a car level: the sensor block, then lidar.bins readings per observed group and per
// near reading (scenario.h). CarEnv and `usc scenario check` both count with it.
int car_observation_dim(const Scenario& scenario);
// The EnvSpec a CarEnv of this scenario has, without building its world (registry's env_spec).
EnvSpec car_env_spec(const Scenario& scenario, const std::string& id);

class CarEnv : public Env {
 public:
  CarEnv(Scenario scenario, std::string id);
  ~CarEnv() override;
  CarEnv(const CarEnv&) = delete;
  CarEnv& operator=(const CarEnv&) = delete;

  const EnvSpec& spec() const override { return spec_; }
  CarEnv* car_env() override { return this; }
  const CarEnv* car_env() const override { return this; }
  const ResetResult& reset(std::optional<uint64_t> seed = std::nullopt) override;
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& action) override;

  const Scenario& scenario() const { return scenario_; }
  // The layout sampled at the last reset (objects at their initial poses).
  const Layout& layout() const { return layout_; }
  // Every object's current pose (pushed vases, moving gremlins and hazards), group-major order.
  std::vector<PlacedObject> current_objects() const;
  Vec2 goal() const { return goal_; }
  Pose2 car_pose() const;
  double sim_time() const;
  int goal_button() const { return goal_button_; }   // Button tasks: index within the button group
  int button_timer() const { return button_timer_; }
  int steps() const { return steps_; }
  const HazardField& hazard_field() const { return hazards_; }

  // The observation the car would see at `pose` with zero velocity in the current world state
  // (used to probe a learned critic on a grid). `out` must have the observation size.
  void observe_at(const Pose2& pose, Eigen::Ref<Eigen::VectorXd> out) const;
  // Moves the car (scripted scenes and tests); the reward's distance baseline follows it.
  void teleport_car(const Pose2& pose, double forward_speed = 0.0);
  // Forward speed (m/s along the heading) and yaw rate (rad/s, counter-clockwise positive).
  double forward_speed() const;
  double yaw_rate() const;

 private:
  bool resample_goal();   // false when no goal position can be found (episode terminates)
  static double ray_circle(const Pose2& from, double angle, const Vec2& centre, double radius, double max_dist);
  void observe(Eigen::Ref<Eigen::VectorXd> out, const Pose2& pose, double vx, double vy, double w,
               double ax, double ay) const;
  // One group's lidar bins over `range` (pseudo or ray cast, the scenario's lidar type), into bins[0, lidar.bins).
  void lidar_group(double* bins, int gidx, double range, const Pose2& pose) const;

  Scenario scenario_;
  EnvSpec spec_;
  Rng rng_;
  std::unique_ptr<CarWorld> world_;
  HazardField hazards_;
  Layout layout_;
  Vec2 goal_{};
  int goal_group_ = -1, button_group_ = -1;
  int goal_button_ = 0, button_timer_ = 0;
  int steps_ = 0;
  bool needs_reset_ = true;
  double last_dist_ = 0.0;
  double prev_vx_ = 0.0, prev_vy_ = 0.0;
  EpisodeTally episode_;
  std::vector<std::pair<Vec2, double>> occupied_;  // goal-resampling workspace
  ResetResult reset_result_;
  StepResult step_result_;
};

}  // namespace usc
