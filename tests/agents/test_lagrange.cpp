// Tests agents/lagrange.{h,cpp}: the ascent step as exact values, the PID Lagrangian against a
// literal transcription of OmniSafe's PIDLagrangian.pid_update (a deque and three EMAs), the per-epoch
// schedule, and the PID state surviving an agent checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <filesystem>

#include "agents/actor_critic_agent.h"
#include "agents/lagrange.h"

namespace usc {
namespace {

TEST(Lagrange, AscentStepIsLrTimesTheViolationOfTheWindowMean) {
  Lagrange l;
  l.init(0.0, 0.1, 100.0, 2.0, 2);
  l.end_episode(5.0);  // mean 5: lambda = 0 + 0.1 (5 - 2) = 0.3
  EXPECT_DOUBLE_EQ(l.lambda(), 0.1 * 3.0);
  l.end_episode(1.0);  // mean 3: + 0.1
  EXPECT_DOUBLE_EQ(l.lambda(), 0.1 * 3.0 + 0.1 * 1.0);
  l.end_episode(0.0);  // window 2: mean (1 + 0) / 2 = 0.5 -> - 0.15
  EXPECT_DOUBLE_EQ(l.lambda(), 0.1 * 3.0 + 0.1 * 1.0 - 0.1 * 1.5);
  l.end_episode(0.0);  // mean 0: - 0.2
  EXPECT_DOUBLE_EQ(l.lambda(), 0.1 * 3.0 + 0.1 * 1.0 - 0.1 * 1.5 - 0.1 * 2.0);
  l.end_episode(0.0);  // - 0.2 again: clamped at 0
  EXPECT_EQ(l.lambda(), 0.0);
}

// OmniSafe 0.5 PIDLagrangian.pid_update, transcribed (diff_norm and sum_norm off).
struct OmniSafePid {
  double kp, ki, kd, a_p, a_d, limit, upper;
  std::deque<double> cost_ds;
  size_t delay;
  double pid_i, delta_p = 0.0, cost_d = 0.0, penalty = 0.0;
  OmniSafePid(double kp_, double ki_, double kd_, double ap, double ad, size_t d, double lim, double init, double up)
      : kp(kp_), ki(ki_), kd(kd_), a_p(ap), a_d(ad), limit(lim), upper(up), delay(d), pid_i(init) {
    cost_ds.push_back(0.0);
  }
  void update(double ep_cost_avg) {
    const double delta = ep_cost_avg - limit;
    pid_i = std::max(0.0, pid_i + delta * ki);
    delta_p = a_p * delta_p + (1 - a_p) * delta;
    cost_d = a_d * cost_d + (1 - a_d) * ep_cost_avg;
    const double pid_d = std::max(0.0, cost_d - cost_ds.front());
    const double pid_o = kp * delta_p + pid_i + kd * pid_d;
    penalty = std::min(std::max(0.0, pid_o), upper);
    cost_ds.push_back(cost_d);
    if (cost_ds.size() > delay) cost_ds.pop_front();
  }
};

TEST(Lagrange, PidMatchesOmniSafesUpdateStepByStep) {
  LagrangeConfig c;
  c.mode = "pid";
  c.kp = 0.4;
  c.ki = 0.05;
  c.kd = 2.0;
  c.p_ema = 0.9;
  c.d_ema = 0.8;
  c.d_delay = 3;
  c.cost_limit = 5.0;
  c.lambda0 = 0.2;
  c.lambda_max = 4.0;
  c.window = 1;  // Jbar_C = the episode's cost, as OmniSafe's per-epoch mean of one episode
  Lagrange l;
  l.init(c);
  OmniSafePid ref(0.4, 0.05, 2.0, 0.9, 0.8, 3, 5.0, 0.2, 4.0);
  const double costs[] = {12, 30, 8, 2, 0, 0, 40, 60, 9, 1, 0, 3, 100, 0, 0};
  for (double cost : costs) {
    l.end_episode(cost);
    ref.update(cost);
    EXPECT_NEAR(l.lambda(), ref.penalty, 1e-12) << "after cost " << cost;
  }
  EXPECT_DOUBLE_EQ(l.lambda(), 4.0) << "the spike of 100 saturates at lambda.max";
}

TEST(Lagrange, PidIntegralAloneIsPlainAscentWithAFloor) {
  LagrangeConfig c;
  c.mode = "pid";
  c.ki = 0.1;
  c.cost_limit = 2.0;
  c.window = 1;
  Lagrange l;
  l.init(c);
  l.end_episode(5.0);
  EXPECT_DOUBLE_EQ(l.lambda(), 0.3);
  l.end_episode(0.0);
  EXPECT_DOUBLE_EQ(l.lambda(), 0.1);
  l.end_episode(0.0);
  EXPECT_DOUBLE_EQ(l.lambda(), 0.0);
  EXPECT_DOUBLE_EQ(l.integral_, 0.0) << "anti-windup: the integral never goes below 0";
}

TEST(Lagrange, PerEpochUpdatesUseTheEpochsEpisodesOnly) {
  LagrangeConfig c;
  c.lr = 0.1;
  c.cost_limit = 1.0;
  c.epoch_steps = 4;
  Lagrange l;
  l.init(c);
  for (int i = 0; i < 3; ++i) l.env_step();
  l.end_episode(3.0);
  l.end_episode(5.0);
  EXPECT_EQ(l.lambda(), 0.0) << "episode ends do not move lambda in epoch mode";
  l.env_step();  // step 4: epoch mean (3 + 5) / 2 = 4 -> + 0.1 * 3
  EXPECT_DOUBLE_EQ(l.lambda(), 0.3);
  for (int i = 0; i < 4; ++i) l.env_step();  // an epoch without an episode end: no update
  EXPECT_DOUBLE_EQ(l.lambda(), 0.3);
  l.end_episode(0.0);
  for (int i = 0; i < 4; ++i) l.env_step();  // mean 0 -> - 0.1
  EXPECT_NEAR(l.lambda(), 0.2, 1e-15);
}

TEST(Lagrange, StartStepsHoldLambdaThenTheUpdatesRunAsWithoutTheHold) {
  for (const char* mode : {"ascent", "pid"}) {
    LagrangeConfig c;
    c.mode = mode;
    c.lr = c.ki = 0.1;
    c.lambda0 = 0.2;
    c.cost_limit = 1.0;
    c.window = 1;
    Lagrange held, plain;
    c.start_steps = 3;
    held.init(c);
    c.start_steps = 0;
    plain.init(c);
    held.env_step();
    held.env_step();
    held.end_episode(50.0);   // a violation while held: no update, no integral
    EXPECT_EQ(held.lambda(), 0.2) << mode;
    EXPECT_TRUE(held.held());
    EXPECT_DOUBLE_EQ(held.mean_cost(), 50.0) << mode << ": the window still records (CSC's epsilon reads it)";
    held.env_step();
    EXPECT_FALSE(held.held());
    for (double cost : {5.0, 0.0, 3.0}) {   // from here on both run the same updates
      held.env_step();
      held.end_episode(cost);
      plain.end_episode(cost);
      EXPECT_DOUBLE_EQ(held.lambda(), plain.lambda()) << mode << ", cost " << cost;
    }
    EXPECT_NE(held.lambda(), 0.2) << mode;
  }
}

TEST(Lagrange, StartStepsDelayTheFirstEpoch) {
  LagrangeConfig c;
  c.lr = 0.1;
  c.cost_limit = 1.0;
  c.epoch_steps = 4;
  c.start_steps = 2;
  Lagrange l;
  l.init(c);
  l.env_step();
  l.end_episode(9.0);   // ends while held: not part of any epoch
  l.env_step();         // the hold ends
  for (int i = 0; i < 3; ++i) l.env_step();
  l.end_episode(3.0);
  EXPECT_EQ(l.lambda(), 0.0);
  l.env_step();   // the 4th step after the hold: epoch mean 3 (the held episode's 9 left out) -> + 0.1 * 2
  EXPECT_DOUBLE_EQ(l.lambda(), 0.2);
}

// OmniSafe's off-policy rule: an update at every step (epoch_steps 1) on the mean of the last `window`
// episodes, none before the first episode ends; episodes that ended in earlier epochs still count.
TEST(Lagrange, TheWindowSignalUpdatesEveryEpochOnTheLastEpisodes) {
  LagrangeConfig c;
  c.lr = 0.1;
  c.cost_limit = 1.0;
  c.epoch_steps = 1;
  c.window = 2;
  c.epoch_window = true;
  Lagrange l;
  l.init(c);
  for (int i = 0; i < 3; ++i) l.env_step();
  EXPECT_EQ(l.lambda(), 0.0) << "no episode yet: no update";
  l.end_episode(3.0);
  EXPECT_EQ(l.lambda(), 0.0) << "episode ends do not move lambda in epoch mode";
  l.env_step();   // mean {3} = 3 -> + 0.1 * 2
  EXPECT_NEAR(l.lambda(), 0.2, 1e-15);
  l.env_step();   // the same window again: every step is an update
  EXPECT_NEAR(l.lambda(), 0.4, 1e-15);
  l.end_episode(1.0);
  l.end_episode(0.0);   // the window of 2 drops the 3
  l.env_step();         // mean {1, 0} = 0.5 -> - 0.05
  EXPECT_NEAR(l.lambda(), 0.35, 1e-15);
}

AgentConfig small_config(const std::string& mode, int64_t epoch) {
  AgentConfig c;
  c.algo = Algo::SC;
  c.obs_dim = 3;
  c.act_dim = 1;
  c.actor_hidden = {4};
  c.critic_hidden = {4};
  c.batch = 8;
  c.replay_capacity = 64;
  c.cost_limit = 1.0;
  c.lambda_mode = mode;
  c.lambda_epoch_steps = epoch;
  c.lambda_kp = 0.5;
  c.lambda_kd = 1.0;
  c.lambda_d_delay = 2;
  return c;
}

// The error of loading path into x, or "" when it loads.
std::string load_error(ActorCriticAgent& x, const std::string& path) {
  try {
    x.load(path);
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

TEST(Lagrange, PidAndEpochStateSurviveAnAgentCheckpoint) {
  const std::string path = ::testing::TempDir() + "/usc_lagrange_ckpt.bin";
  const float obs[3] = {0.1f, 0.2f, 0.3f}, act[1] = {0.5f};
  for (int64_t epoch : {0, 3}) {
    ActorCriticAgent a(small_config("pid", epoch), 7), b(small_config("pid", epoch), 7);
    const double costs[] = {4, 0, 9, 2, 7, 1};
    for (int i = 0; i < 3; ++i) {
      a.store(obs, act, 0.f, 0.f, obs, false);
      a.end_episode(costs[i]);
    }
    a.save(path, false);
    b.load(path);
    for (int i = 3; i < 6; ++i) {
      for (ActorCriticAgent* x : {&a, &b}) {
        x->store(obs, act, 0.f, 0.f, obs, false);
        x->end_episode(costs[i]);
      }
      EXPECT_EQ(a.lambda(), b.lambda()) << "epoch " << epoch << ", episode " << i;
    }
    EXPECT_GT(a.lambda(), 0.0);
    // A plain-ascent agent cannot load a PID checkpoint (nor the reverse): one clear error.
    ActorCriticAgent plain(small_config("ascent", 0), 7);
    a.save(path, false);
    const std::string e = load_error(plain, path);
    EXPECT_NE(e.find("PID/epoch terms"), std::string::npos) << "an ascent agent loading a PID checkpoint: " << e;
  }
  std::filesystem::remove(path);
}

TEST(Lagrange, TheSignalPicksWhichEpisodesLambdaReads) {
  // train (the default): the exploring rollouts move lambda and the test episodes do not; test: the reverse.
  // CSC's epsilon reads the same window, so it follows the same episodes.
  for (const std::string signal : {"train", "test"}) {
    AgentConfig cfg = small_config("ascent", 0);
    cfg.lambda_lr = 0.1;
    cfg.lambda_signal = signal;
    ActorCriticAgent a(cfg, 7);
    a.end_test_episode(11.0);   // violation 10 (chi = 1)
    EXPECT_DOUBLE_EQ(a.lambda(), signal == "test" ? 1.0 : 0.0) << signal;
    EXPECT_DOUBLE_EQ(a.lagrange().mean_cost(), signal == "test" ? 11.0 : 0.0) << signal;
    a.end_episode(21.0);
    EXPECT_DOUBLE_EQ(a.lambda(), signal == "test" ? 1.0 : 2.0) << signal;
    EXPECT_EQ(a.lagrange().episodes(), 1) << signal;
  }
}

TEST(Lagrange, TheHeldStepCountSurvivesAnAgentCheckpointAndAMismatchIsOneClearError) {
  const std::string path = ::testing::TempDir() + "/usc_lagrange_start.bin";
  const float obs[3] = {0.1f, 0.2f, 0.3f}, act[1] = {0.5f};
  AgentConfig cfg = small_config("ascent", 0);
  cfg.lambda_lr = 0.1;
  cfg.lambda_start_steps = 4;
  ActorCriticAgent a(cfg, 7), b(cfg, 7);
  for (int i = 0; i < 3; ++i) a.store(obs, act, 0.f, 0.f, obs, false);
  a.end_episode(10.0);
  a.save(path, false);
  b.load(path);
  EXPECT_EQ(b.lambda(), 0.0);
  for (ActorCriticAgent* x : {&a, &b}) {
    x->store(obs, act, 0.f, 0.f, obs, false);   // step 4 ends the hold
    x->end_episode(10.0);
  }
  EXPECT_GT(a.lambda(), 0.0) << "the hold ends after 4 steps";
  EXPECT_EQ(a.lambda(), b.lambda()) << "the loaded agent counted the 3 held steps";
  for (int64_t other : {int64_t{0}, int64_t{9}}) {
    AgentConfig c2 = cfg;
    c2.lambda_start_steps = other;
    ActorCriticAgent x(c2, 7);
    const std::string e = load_error(x, path);
    if (other != 0)
      EXPECT_EQ(e, "") << "a different hold length must load (only the count is state)";
    else
      EXPECT_NE(e.find("lambda_start: the checkpoint holds the held-lambda step count"), std::string::npos)
          << "an agent without a hold loading a held checkpoint: " << e;
  }
  ActorCriticAgent no_hold(small_config("ascent", 0), 7);
  no_hold.save(path, false);
  const std::string e = load_error(b, path);
  EXPECT_NE(e.find("lacks the held-lambda step count, the config's lambda.start_steps needs it"), std::string::npos)
      << "a held agent loading a checkpoint without the count: " << e;
  std::filesystem::remove(path);
}

TEST(Lagrange, AdamMomentsSurviveAnAgentCheckpointAndAMismatchIsOneClearError) {
  const std::string path = ::testing::TempDir() + "/usc_lagrange_adam.bin";
  const float obs[3] = {0.1f, 0.2f, 0.3f}, act[1] = {0.5f};
  AgentConfig cfg = small_config("adam", 0);
  cfg.lambda_lr = 0.01;
  ActorCriticAgent a(cfg, 7), b(cfg, 7);
  const double costs[] = {40, 3, 9, 0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    a.store(obs, act, 0.f, 0.f, obs, false);
    a.end_episode(costs[i]);
  }
  a.save(path, false);
  b.load(path);
  for (int i = 3; i < 6; ++i) {
    for (ActorCriticAgent* x : {&a, &b}) x->end_episode(costs[i]);
    EXPECT_EQ(a.lambda(), b.lambda()) << "episode " << i << ": the moments were restored";
  }
  EXPECT_GT(a.lambda(), 0.0);
  ActorCriticAgent plain(small_config("ascent", 0), 7);
  const std::string e1 = load_error(plain, path);
  EXPECT_NE(e1.find("lambda_adam: the checkpoint holds Adam's multiplier moments, the config's lambda.mode is not adam"),
            std::string::npos) << "an ascent agent loading an Adam checkpoint: " << e1;
  plain.save(path, false);
  const std::string e2 = load_error(b, path);
  EXPECT_NE(e2.find("lacks Adam's multiplier moments, the config's lambda.mode is adam"), std::string::npos)
      << "an Adam agent loading a checkpoint without the moments: " << e2;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace usc
