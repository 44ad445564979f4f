// MujocoTask, the base of the MuJoCo tasks: the EnvSpec from a task's spec, the order of the hooks
// in reset() and step(), action checks and clipping, truncation and episode totals, the crash rule
// on an unstable state, and a MuJoCo error inside the substeps.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "common/error.h"
#include "testbed/mujoco/mujoco_errors.h"
#include "testbed/mujoco/mujoco_task.h"

namespace usc {
namespace {

// A cart on a rail (one slider, one motor); the observation is (x, v).
const char* kSlider =
    "<mujoco><option timestep=\"0.01\"/><worldbody><body><joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>"
    "<geom type=\"box\" size=\"0.1 0.1 0.1\" mass=\"1\"/></body></worldbody>"
    "<actuator><motor joint=\"x\" ctrllimited=\"true\" ctrlrange=\"-1 1\"/></actuator></mujoco>";

// A toy task that records which hook ran, and pays reward = x and cost = 1 when x > 0.
class ToyTask : public MujocoTask {
 public:
  explicit ToyTask(ModelPtr model, int act_dim = 1, int max_steps = 3) : MujocoTask(std::move(model), "toy.xml") {
    MujocoTaskSpec t;
    t.id = "Toy";
    t.obs_dim = 2;
    t.act_dim = act_dim;
    t.substeps = 4;
    t.max_episode_steps = max_steps;
    t.cost_limit = 2.5;
    declare(t);
  }
  std::string log;
  double last_action = 0.0;
  double start_velocity = 0.0;

 private:
  void reset_state(Rng&) override {
    log += "reset_state ";
    data_->qvel[0] = start_velocity;
  }
  void after_reset(Rng&) override { log += "after_reset "; }
  void apply_action(const double* a) override {
    log += "apply_action ";
    if (model_->nu > 0) data_->ctrl[0] = last_action = a[0];
  }
  void after_substeps() override { log += "after_substeps "; }
  void score(StepResult& r) override {
    log += "score ";
    r.reward = data_->qpos[0];
    r.cost = data_->qpos[0] > 0.0 ? 1.0 : 0.0;
    r.info.add_part("cost_toy", r.cost);
  }
  void on_unstable() override { log += "on_unstable "; }
  void observe(Eigen::VectorXd& out) const override {
    out[0] = data_->qpos[0];
    out[1] = data_->qvel[0];
  }
};

ModelPtr slider() { return load_mujoco_model_from_string(kSlider, "slider.xml"); }

TEST(MujocoTask, SpecComesFromTheTaskSpec) {
  ToyTask env(slider());
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.id, "Toy");
  EXPECT_EQ(s.observation_space.shape, std::vector<int>{2});
  EXPECT_TRUE(std::isinf(s.observation_space.high[0]));
  EXPECT_EQ(s.action_space.size(), 1);
  EXPECT_EQ(s.action_space.low[0], -1.0);
  EXPECT_EQ(s.action_space.high[0], 1.0);
  EXPECT_EQ(s.max_episode_steps, 3);
  EXPECT_DOUBLE_EQ(s.dt, 0.04);   // 4 substeps x 0.01 s
  EXPECT_EQ(s.cost_limit, 2.5);
  EXPECT_THROW(ToyTask(nullptr), UscError);
}

TEST(MujocoTask, HooksRunInOrder) {
  ToyTask env(slider());
  env.reset(0);
  EXPECT_EQ(env.log, "reset_state after_reset ");
  env.log.clear();
  const StepResult& r = env.step(Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_EQ(env.log, "apply_action after_substeps score ");
  EXPECT_EQ(env.steps(), 1);
  EXPECT_EQ(r.info.n_parts, 1);
  EXPECT_GT(r.obs[0], 0.0);                        // pushed forward for 4 substeps
  EXPECT_EQ(r.reward, r.obs[0]);
  EXPECT_EQ(*r.info.part("cost_toy"), 1.0);
}

TEST(MujocoTask, ActionIsCheckedAndClipped) {
  ToyTask env(slider());
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(1)), UscError);   // before reset
  env.reset(0);
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(2)), UscError);
  EXPECT_THROW(env.step(Eigen::VectorXd::Constant(1, std::nan(""))), UscError);
  env.step(Eigen::VectorXd::Constant(1, 7.0));
  EXPECT_EQ(env.last_action, 1.0);
  env.step(Eigen::VectorXd::Constant(1, -3.0));
  EXPECT_EQ(env.last_action, -1.0);
}

TEST(MujocoTask, TruncatesAtTheEpisodeLengthWithTotals) {
  ToyTask env(slider());
  env.reset(0);
  double ret = 0.0;
  for (int t = 1; t <= 3; ++t) {
    const StepResult& r = env.step(Eigen::VectorXd::Constant(1, 1.0));
    ret += r.reward;
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, t == 3);
    EXPECT_EQ(r.info.episode_done, t == 3);
    if (t == 3) {
      EXPECT_EQ(r.info.episode_length, 3);
      EXPECT_EQ(r.info.episode_return, ret);
      EXPECT_EQ(r.info.episode_cost, 3.0);
    }
  }
  EXPECT_THROW(env.step(Eigen::VectorXd::Zero(1)), UscError);   // the episode ended
  env.reset();
  EXPECT_EQ(env.steps(), 0);
  EXPECT_NO_THROW(env.step(Eigen::VectorXd::Zero(1)));
}

TEST(MujocoTask, UnstableStateFollowsTheCrashRule) {
  ToyTask env(slider(), 1, 100);
  env.start_velocity = 1e12;   // above MuJoCo's 1e10 bad-qvel limit: it warns and resets the data
  env.reset(0);
  env.log.clear();
  const StepResult& r = env.step(Eigen::VectorXd::Zero(1));
  EXPECT_EQ(env.log, "apply_action after_substeps on_unstable ");   // no score()
  EXPECT_TRUE(r.info.cost_exception);
  EXPECT_EQ(*r.info.part("cost_exception"), 1.0);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(r.cost, 1.0);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_TRUE(r.info.episode_done);
  EXPECT_TRUE(r.obs.allFinite());
  env.start_velocity = 0.0;
  env.reset(0);
  EXPECT_FALSE(env.step(Eigen::VectorXd::Zero(1)).info.cost_exception);
}

TEST(MujocoTask, MujocoErrorInsideTheSubstepsNeedsAReset) {
  // Its 400-number stack is too small once the boxes touch: mj_step raises a MuJoCo error.
  const ModelPtr m = load_mujoco_model_from_string(
      "<mujoco><size nstack=\"400\"/><worldbody><geom type=\"plane\" size=\"1 1 1\"/>"
      "<body pos=\"0 0 0.1\"><freejoint/><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>"
      "<body pos=\"0 0 0.35\"><freejoint/><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>"
      "</worldbody></mujoco>",
      "tiny_stack.xml");
  ToyTask env(m, 0, 1000);
  env.reset(0);
  bool threw = false;
  for (int t = 0; t < 100 && !threw; ++t) {
    try {
      env.step(Eigen::VectorXd::Zero(0));
    } catch (const MujocoError&) {
      threw = true;
    }
  }
  ASSERT_TRUE(threw);
  try {
    env.step(Eigen::VectorXd::Zero(0));
    FAIL() << "stepped on a broken mjData";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("before reset"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace usc
