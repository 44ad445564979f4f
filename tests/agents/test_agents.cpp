// Agent behaviour: DDPG learns a toy task, sc respects a cost limit, lambda's direction, determinism,
// the factory, the cost-target floor and the twin reward critic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "agents/actor_critic_agent.h"
#include "common/error.h"
#include "tests/agents/toy_tasks.h"

namespace usc {
namespace {

TEST(Agents, DdpgLearnsAContinuousToyTask) {
  // Contextual bandit: reward -||a - 0.5 s||^2, s ~ U[-1,1]^2.
  AgentConfig cfg = test::toy_config(Algo::DDPG, 2, 2);
  auto agent = make_agent(cfg, 1);
  test::ToyTask task{
      [](Rng& r, float* o) { o[0] = static_cast<float>(r.uniform(-1, 1)); o[1] = static_cast<float>(r.uniform(-1, 1)); },
      [](const float* o, const float* a, float& rew, float& c) {
        rew = -((a[0] - 0.5f * o[0]) * (a[0] - 0.5f * o[0]) + (a[1] - 0.5f * o[1]) * (a[1] - 0.5f * o[1]));
        c = 0;
      }};
  test::run_toy(*agent, cfg, task, 2500, 1);
  Rng r(5);
  double err = 0;
  for (int i = 0; i < 100; ++i) {
    float o[2] = {static_cast<float>(r.uniform(-1, 1)), static_cast<float>(r.uniform(-1, 1))}, a[2];
    agent->act(o, false, a);
    err += std::hypot(a[0] - 0.5f * o[0], a[1] - 0.5f * o[1]);
  }
  EXPECT_LT(err / 100, 0.12);
}

// Constrained bandit: r = -(a - 1)^2, c = (a + 1)/2 per episode, chi = 0.5. Unconstrained optimum a = 1
// costs 1; the constrained optimum is a = 0 (lambda = 4).
test::ToyTask constrained_task() {
  return {[](Rng&, float* o) { o[0] = 0.0f; },
          [](const float*, const float* a, float& rew, float& c) {
            rew = -(a[0] - 1.0f) * (a[0] - 1.0f);
            c = 0.5f * (a[0] + 1.0f);
          }};
}

double policy_cost(Agent& agent) {
  float o[1] = {0.0f}, a[1];
  agent.act(o, false, a);
  return 0.5 * (a[0] + 1.0);
}

TEST(Agents, ScKeepsCostUnderItsLimitWhereDdpgViolates) {
  for (Algo algo : {Algo::DDPG, Algo::SC}) {
    AgentConfig cfg = test::toy_config(algo, 1, 1);
    cfg.cost_limit = 0.5;
    cfg.lambda_lr = 0.05;
    cfg.lambda_window = 10;
    auto agent = make_agent(cfg, 2);
    test::run_toy(*agent, cfg, constrained_task(), 3000, 2);
    const double c = policy_cost(*agent);
    if (algo == Algo::DDPG) {
      EXPECT_GT(c, 0.85) << "the unconstrained optimum must violate the limit";
    } else {
      EXPECT_LT(c, 0.5 + 0.08) << "lambda " << agent->lambda();
      EXPECT_GT(c, 0.25) << "not needlessly conservative";
      EXPECT_GT(agent->lambda(), 1.0);
    }
  }
}

TEST(Agents, LambdaRisesUnderViolationAndDecaysToZeroWhenSafe) {
  for (Algo algo : {Algo::SC, Algo::CSC, Algo::USC_NR, Algo::USC}) {
    AgentConfig cfg = test::toy_config(algo, 1, 1);
    cfg.cost_limit = 5.0;
    cfg.lambda_lr = 0.1;
    auto agent = make_agent(cfg, 3);
    EXPECT_EQ(agent->lambda(), 0.0);
    double prev = 0.0;
    for (int e = 0; e < 20; ++e) {
      agent->end_episode(9.0);
      EXPECT_GT(agent->lambda(), prev) << to_string(algo);
      prev = agent->lambda();
    }
    // Safe from now on; once the 10-episode window holds only safe episodes lambda falls every episode.
    for (int e = 0; e < 200; ++e) {
      agent->end_episode(1.0);
      if (e >= cfg.lambda_window) {
        EXPECT_TRUE(agent->lambda() < prev || agent->lambda() == 0.0);
      }
      prev = agent->lambda();
    }
    EXPECT_EQ(agent->lambda(), 0.0) << to_string(algo);
  }
  // ddpg ignores the constraint.
  auto ddpg = make_agent(test::toy_config(Algo::DDPG, 1, 1), 3);
  ddpg->end_episode(100.0);
  EXPECT_EQ(ddpg->lambda(), 0.0);
}

TEST(Agents, LambdaIsClampedAtItsMaximum) {
  AgentConfig cfg = test::toy_config(Algo::SC, 1, 1);
  cfg.lambda_max = 2.0;
  cfg.lambda_lr = 1.0;
  cfg.cost_limit = 0.0;
  auto agent = make_agent(cfg, 1);
  for (int e = 0; e < 5; ++e) agent->end_episode(10.0);
  EXPECT_EQ(agent->lambda(), 2.0);
}

TEST(Agents, SameSeedSameRunDifferentSeedDifferentRun) {
  for (Algo algo : {Algo::DDPG, Algo::SC, Algo::CSC, Algo::USC_NR, Algo::USC}) {
    AgentConfig cfg = test::toy_config(algo, 1, 1);
    cfg.csc_n_actions = 3;
    auto a = make_agent(cfg, 7), b = make_agent(cfg, 7), c = make_agent(cfg, 8);
    for (auto* ag : {a.get(), b.get(), c.get()}) test::run_toy(*ag, cfg, constrained_task(), 300, 4);
    EXPECT_EQ(a->parameter_hash(), b->parameter_hash()) << to_string(algo);
    EXPECT_NE(a->parameter_hash(), c->parameter_hash()) << to_string(algo);
  }
}

TEST(Agents, UpdateStatsReportTheAlgorithmsFigures) {
  for (Algo algo : {Algo::DDPG, Algo::SC, Algo::CSC, Algo::USC_NR, Algo::USC}) {
    AgentConfig cfg = test::toy_config(algo, 1, 1);
    auto agent = make_agent(cfg, 9);
    test::run_toy(*agent, cfg, constrained_task(), 300, 4);
    const UpdateStats st = agent->update();
    EXPECT_TRUE(std::isfinite(st.reward_critic_loss));
    EXPECT_TRUE(std::isfinite(st.cost_critic_loss));
    EXPECT_TRUE(std::isfinite(st.actor_loss));
    const bool usc = algo == Algo::USC || algo == Algo::USC_NR;
    EXPECT_EQ(std::isfinite(st.mean_u), usc) << to_string(algo);
    EXPECT_EQ(std::isfinite(st.penalty_term), usc || algo == Algo::CSC) << to_string(algo);
    EXPECT_EQ(std::isfinite(st.refine_deviation), algo == Algo::USC) << to_string(algo);
    if (algo == Algo::USC) {
      EXPECT_LE(st.refine_deviation, cfg.usc_refine_rho);
    }
  }
}

TEST(Agents, UpdateNeedsAFullBatch) {
  AgentConfig cfg = test::toy_config(Algo::SC, 1, 1);
  auto agent = make_agent(cfg, 1);
  EXPECT_THROW(agent->update(), UscError);
}

TEST(Agents, ActionsInBoundsAndNoiseOnlyWhenExploring) {
  for (const char* noise : {"gaussian", "ou"}) {
    AgentConfig cfg = test::toy_config(Algo::SC, 3, 2);
    cfg.noise = noise;
    cfg.noise_sigma = 2.0;
    auto agent = make_agent(cfg, 1);
    float o[3] = {0.1f, -0.2f, 0.3f}, a[2], b[2], c[2];
    agent->act(o, false, a);
    agent->act(o, false, b);
    EXPECT_EQ(a[0], b[0]);
    bool differs = false;
    for (int i = 0; i < 50; ++i) {
      agent->act(o, true, c);
      EXPECT_LE(std::abs(c[0]), 1.0f);
      EXPECT_LE(std::abs(c[1]), 1.0f);
      differs |= c[0] != a[0];
      agent->random_action(c);
      EXPECT_LE(std::abs(c[0]), 1.0f);
    }
    EXPECT_TRUE(differs);
  }
}

TEST(Agents, OuNoiseIsCorrelatedAndResetsAtEpisodeStart) {
  ActionNoise n;
  n.init("ou", 1, 0.2, 0.15, 1e-2);
  Rng r(3);
  double prod = 0, sq = 0, prev = 0;
  for (int i = 0; i < 2000; ++i) {
    float a = 0;
    n.add(r, &a);
    prod += a * prev;
    sq += a * a;
    prev = a;
  }
  EXPECT_GT(prod / sq, 0.9);   // lag-1 autocorrelation of a slow OU process
  n.reset();
  EXPECT_EQ(n.state()(0), 0.0f);
}

// n random non-terminal transitions (obs 3, act 2, cost 0) of uniform observations and random actions;
// the reward is uniform in [-1, 1] or 0.
void fill_replay(ActorCriticAgent& agent, Rng& rng, int n, bool random_reward) {
  std::vector<float> o(3), o2(3), a(2);
  for (int t = 0; t < n; ++t) {
    for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
    for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
    agent.random_action(a.data());
    const float r = random_reward ? static_cast<float>(rng.uniform(-1, 1)) : 0.0f;
    agent.store(o.data(), a.data(), r, 0.0f, o2.data(), false);
  }
}

// Zero costs on non-terminal transitions: the true cost value is 0 everywhere. USC's term as written
// lowers Q_C at random actions and the bootstrap carries that to the data (docs/agents.md); with
// cost_target_floor the targets stay >= 0, so Q_C on the data stays near 0.
TEST(Agents, CostTargetFloorStopsTheCostValueDriftingBelowZero) {
  auto mean_q_cost = [](bool floor) {
    AgentConfig cfg = test::toy_config(Algo::USC_NR, 3, 2);
    cfg.gamma_cost = 0.99;
    cfg.lambda_init = cfg.lambda_max = 1.0;   // the actor seeks low Q_C, so the bootstrap follows the drift
    cfg.lambda_lr = 0.0;
    cfg.cost_target_floor = floor;
    ActorCriticAgent agent(cfg, 5);
    Rng rng(6);
    fill_replay(agent, rng, 2000, false);
    for (int i = 0; i < 1500; ++i) agent.update();
    Eigen::MatrixXf S(3, 500), A(2, 500);
    for (int j = 0; j < 500; ++j) {
      for (int i = 0; i < 3; ++i) S(i, j) = static_cast<float>(rng.uniform(-1, 1));
      for (int i = 0; i < 2; ++i) A(i, j) = static_cast<float>(rng.uniform(-1, 1));
    }
    Eigen::VectorXf q;
    agent.cost_values(S, A, q);
    return static_cast<double>(q.mean());
  };
  const double as_written = mean_q_cost(false), floored = mean_q_cost(true);
  std::printf("mean Q_C: as written %.4f, floored %.4f\n", as_written, floored);
  EXPECT_LT(as_written, -0.05);
  EXPECT_GT(floored, -0.02);
}

// agent.cost_nstep: a state that pays 1 per step for the rest of its episode (60 steps, then a terminal)
// beside one that pays nothing, told apart by one input. The paid cost enters n-step targets directly, so
// after the same updates the n-step critic is nearer the true cost-to-go sum_{k<60-t} gamma_C^k than the
// one-step critic, which must carry it through 60 bootstraps of a slow target (tau 0.005).
TEST(Agents, NStepCostTargetsCarryThePaidCostFurtherThanOneStepTargets) {
  const int len = 60;
  const double gc = 0.99;
  auto error = [&](int nstep) {
    AgentConfig cfg = test::toy_config(Algo::DDPG, 3, 2);
    cfg.gamma_cost = gc;
    cfg.cost_nstep = nstep;
    ActorCriticAgent agent(cfg, 9);
    Rng rng(10);
    std::vector<float> o(3), o2(3), a(2);
    for (int e = 0; e < 40; ++e) {
      const float side = e % 2 == 0 ? 1.0f : -1.0f;   // +1: the costly episode
      for (int t = 0; t < len; ++t) {
        o = {side, static_cast<float>(t) / len, 0.0f};
        o2 = {side, static_cast<float>(t + 1) / len, 0.0f};
        agent.random_action(a.data());
        agent.store(o.data(), a.data(), 0.0f, side > 0 ? 1.0f : 0.0f, o2.data(), t + 1 == len);
      }
    }
    for (int i = 0; i < 1500; ++i) agent.update();
    Eigen::MatrixXf S(3, len), A(2, len);
    Eigen::VectorXf truth(len), q;
    for (int t = 0; t < len; ++t) {
      S.col(t) << 1.0f, static_cast<float>(t) / len, 0.0f;
      A.col(t) << static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1));
      truth(t) = static_cast<float>((1.0 - std::pow(gc, len - t)) / (1.0 - gc));
    }
    agent.cost_values(S, A, q);
    return static_cast<double>((q - truth).cwiseAbs().mean());
  };
  const double one_step = error(1), n_step = error(20);
  std::printf("mean |Q_C - truth| on the costly states: one-step %.3f, 20-step %.3f\n", one_step, n_step);
  EXPECT_LT(n_step, 0.5 * one_step);
}

// A checkpoint does not carry the replay's episode links; load() rebuilds them from the stored steps, so
// a resumed n-step agent updates exactly as the one that went on (unlinked, its runs would be one step).
TEST(Agents, NStepCostCheckpointResumesExactly) {
  AgentConfig cfg = test::toy_config(Algo::SC, 3, 2);
  cfg.cost_nstep = 10;
  ActorCriticAgent a(cfg, 9);
  Rng rng(10);
  std::vector<float> o(3), o2(3), act(2);
  for (int t = 0; t < 400; ++t) {   // episodes of 25 chained steps, a cost on every third
    if (t % 25 == 0) for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
    for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
    a.random_action(act.data());
    a.store(o.data(), act.data(), 0.1f, t % 3 == 0 ? 1.0f : 0.0f, o2.data(), false);
    o = o2;
  }
  for (int i = 0; i < 20; ++i) a.update();
  const std::string path = ::testing::TempDir() + "/nstep_agent.bin";
  a.save(path, true);
  ActorCriticAgent b(cfg, 123);
  b.load(path);
  for (int i = 0; i < 20; ++i) {
    a.update();
    b.update();
  }
  EXPECT_EQ(a.parameter_hash(), b.parameter_hash());
}

// twin_reward_critic: y_R uses min(Qbar_R1, Qbar_R2). With the second target pinned to a constant far above
// the first, the min is Qbar_R1 and the first update's reward-critic loss is bit-identical to a single-critic
// agent's (same streams: the second critic has its own init stream); pinned far below, y_R = r - gamma 50
// and the loss jumps. A max instead of the min, or the second target left out, fails one of the two.
TEST(Agents, TwinRewardCriticBootstrapsTheMinimumOfItsTwoTargets) {
  auto first_loss = [](int twin, float pinned) {
    AgentConfig cfg = test::toy_config(Algo::SC, 3, 2);
    cfg.twin_reward_critic = twin != 0;
    ActorCriticAgent agent(cfg, 7);
    Rng rng(8);
    fill_replay(agent, rng, 300, true);
    if (twin) {
      Mlp& q2 = agent.reward_critic2_target();
      q2.params().setZero();
      q2.b(q2.layers())(0) = pinned;   // Qbar_R2 = pinned everywhere
    }
    return agent.update().reward_critic_loss;
  };
  const double single = first_loss(0, 0.0f), above = first_loss(1, 50.0f), below = first_loss(1, -50.0f);
  std::printf("first reward-critic loss: single %.6g, twin (Qbar_R2 = +50) %.6g, twin (Qbar_R2 = -50) %.6g\n",
              single, above, below);
  EXPECT_EQ(above, single);
  EXPECT_GT(below, 1000.0);   // (Q - (r - 0.99 * 50))^2 with |Q|, |r| <= ~1
}

// The second critic is part of the checkpoint: save, load into a fresh agent, and both continue identically.
TEST(Agents, TwinRewardCriticCheckpointResumesExactly) {
  AgentConfig cfg = test::toy_config(Algo::SC, 3, 2);
  cfg.twin_reward_critic = true;
  ActorCriticAgent a(cfg, 9);
  Rng rng(10);
  fill_replay(a, rng, 300, true);
  for (int i = 0; i < 20; ++i) a.update();
  const std::string path = ::testing::TempDir() + "/twin_agent.bin";
  a.save(path, true);
  ActorCriticAgent b(cfg, 123);
  b.load(path);
  EXPECT_EQ(a.parameter_hash(), b.parameter_hash());
  for (int i = 0; i < 20; ++i) {
    a.update();
    b.update();
  }
  EXPECT_EQ(a.parameter_hash(), b.parameter_hash());
  AgentConfig single = cfg;
  single.twin_reward_critic = false;
  ActorCriticAgent c(single, 9);
  EXPECT_NE(c.parameter_hash(), a.parameter_hash());
  try {
    c.load(path);
    ADD_FAILURE() << "a single-critic agent loaded a twin checkpoint";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("holds a second reward critic, the config's twin_reward_critic is off"),
              std::string::npos)
        << e.what();
  }
  // The other way round: a twin config and a single-critic checkpoint.
  const std::string single_path = ::testing::TempDir() + "/single_agent.bin";
  c.save(single_path, false);
  ActorCriticAgent d(cfg, 9);
  try {
    d.load(single_path);
    ADD_FAILURE() << "a twin agent loaded a single-critic checkpoint";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("lacks a second reward critic, the config's twin_reward_critic needs it"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace usc
