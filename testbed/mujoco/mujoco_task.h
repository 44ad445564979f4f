#pragma once
// One base for the MuJoCo tasks (HalfCheetahVelocity, FetchReachSafe). What every task does the
// same way is written here once: the reset sequence, the substep loop with the instability check,
// the crash rule and the episode bookkeeping. A task declares its spec (MujocoTaskSpec, each key
// once) and fills in what differs through the hooks below, in the shape of EnvPool's MujocoEnv
// (MujocoReset / MujocoStep with a per-task reset_model).
#include <Eigen/Core>

#include <optional>
#include <string>

#include "common/rng.h"
#include "testbed/core/env.h"
#include "testbed/mujoco/mujoco_model.h"

namespace usc {

// What a task declares about itself; the base builds the EnvSpec from it.
struct MujocoTaskSpec {
  const char* id = "";
  int obs_dim = 0;
  int act_dim = 0;              // the action box is [-1, 1]^act_dim
  int substeps = 1;             // mj_step calls per env step; dt = substeps x the model's timestep
  int max_episode_steps = 1000;
  double cost_limit = 0.0;      // chi, the episodic cost limit (EnvSpec::cost_limit)
};

// The EnvSpec of a task, from its declaration and its model's timestep (dt = substeps x timestep).
EnvSpec mujoco_env_spec(const MujocoTaskSpec& t, double timestep);

class MujocoTask : public Env {
 public:
  const EnvSpec& spec() const final { return spec_; }
  // mj_resetData, the task's start state, mj_forward, the task's after-reset work; a new episode.
  const ResetResult& reset(std::optional<uint64_t> seed = std::nullopt) final;
  // Checks and clips the action, hands it to the task, runs the substeps until one is unstable,
  // then lets the task score the step, or on a crash: reward 0, cost 1 (part "cost_exception"),
  // non-finite observation entries 0, truncated. A MuJoCo error inside a call propagates and the
  // env needs reset() before the next step (the mjData may hold a half-finished call).
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& action) final;

  const mjModel_* model() const { return model_.get(); }
  const mjData_* data() const { return data_.get(); }
  int steps() const { return steps_; }   // env steps of the current episode

 protected:
  // Installs the MuJoCo handlers, checks that `model` is there ("<source>: no model") and gives
  // the task its own mjData.
  MujocoTask(ModelPtr model, const std::string& source);
  // Called once by the task's constructor, after its own checks.
  void declare(const MujocoTaskSpec& t);

  // Hooks, in the order reset() and step() call them.
  virtual void reset_state(Rng& rng) = 0;              // after mj_resetData: the start state
  virtual void after_reset(Rng& /*rng*/) {}            // after mj_forward: goals, hazards, derived state
  virtual void apply_action(const double* a) = 0;      // the clipped action (act_dim values)
  virtual void after_substeps() {}                     // still inside the MuJoCo-error guard
  virtual void score(StepResult& r) = 0;               // a stable step: reward, cost, cost parts
  virtual void on_unstable() {}                        // a crashed step (score() is not called)
  virtual void observe(Eigen::VectorXd& out) const = 0;

  bool needs_reset() const { return needs_reset_; }

  ModelPtr model_;
  DataPtr data_;

 private:
  EnvSpec spec_;
  Rng rng_;
  int substeps_ = 1;
  int steps_ = 0;
  bool needs_reset_ = true;
  int unstable_at_reset_ = 0;   // MuJoCo's warning counters after the reset (they never go down)
  Eigen::VectorXd action_;      // the clipped action, sized once
  EpisodeTally episode_;
  ResetResult reset_result_;
  StepResult step_result_;
};

}  // namespace usc
