// CSC's execution-time rejection filter, and whole-agent checkpoints.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include <unistd.h>

#include "agents/actor_critic_agent.h"
#include "agents/rejection_filter.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "tests/agents/toy_tasks.h"

namespace usc {
namespace {

// Q_C(s, a) = 10 max(0, a_0): cost rises with the first action component.
Mlp ramp_critic() {
  Mlp q({2 + 2, 1, 1}, Head::Linear);
  q.params().setZero();
  q.W(1)(0, 2) = 1.0f;   // hidden = relu(a_0)
  q.W(2)(0, 0) = 10.0f;
  return q;
}

TEST(RejectionFilter, PassesSafeActionsUntouched) {
  Mlp q = ramp_critic();
  RejectionFilter f;
  f.prepare(q, 2, 2, 10);
  Rng rng(1);
  const float obs[2] = {0, 0}, pi[2] = {-0.5f, 0.3f}, first[2] = {-0.4f, 0.2f};
  float out[2];
  const FilterResult r = f.choose(q, obs, pi, first, 0.1, 1.5, 100, 0.5, rng, out);
  EXPECT_FALSE(r.activated);
  EXPECT_FALSE(r.fallback);
  EXPECT_EQ(out[0], first[0]);
  EXPECT_EQ(out[1], first[1]);
}

TEST(RejectionFilter, ResamplesUntilQcBelowEpsilon) {
  Mlp q = ramp_critic();
  RejectionFilter f;
  f.prepare(q, 2, 2, 10);
  Rng rng(2);
  const float obs[2] = {0, 0}, pi[2] = {0.1f, 0.0f}, first[2] = {0.3f, 0.0f};   // Q_C(first) = 3
  float out[2];
  const FilterResult r = f.choose(q, obs, pi, first, 0.2, 1.5, 100, 0.5, rng, out);
  EXPECT_TRUE(r.activated);
  EXPECT_FALSE(r.fallback);
  EXPECT_LE(10.0f * std::max(0.0f, out[0]), 0.5f + 1e-6f);
  EXPECT_NEAR(r.q_cost, 10.0f * std::max(0.0f, out[0]), 1e-5f);
}

TEST(RejectionFilter, FallsBackToTheLowestCostCandidate) {
  Mlp q = ramp_critic();
  RejectionFilter f;
  f.prepare(q, 2, 2, 10);
  Rng rng(3);
  const float obs[2] = {0, 0}, pi[2] = {0.9f, 0.0f}, first[2] = {0.95f, 0.0f};
  float out[2];
  // eps below every reachable Q_C: nothing passes; the argmin over the 25 candidates is returned.
  const FilterResult r = f.choose(q, obs, pi, first, 0.05, 1.0, 25, -1.0, rng, out);
  EXPECT_TRUE(r.activated);
  EXPECT_TRUE(r.fallback);
  EXPECT_LT(out[0], first[0]);
  // Replay the candidate draws: the result is their minimum.
  Rng replay(3);
  float best = 0.95f;
  for (int k = 0; k < 24; ++k) {
    float a0 = std::clamp(static_cast<float>(0.9 + 0.05 * replay.normal()), -1.0f, 1.0f);
    replay.normal();   // second action dimension
    best = std::min(best, a0);
  }
  EXPECT_FLOAT_EQ(out[0], best);
}

TEST(RejectionFilter, CscAgentCountsActivationsAndFallbacks) {
  AgentConfig cfg = test::toy_config(Algo::CSC, 2, 2);
  cfg.csc_epsilon_rule = "fixed";
  cfg.csc_epsilon = -1e9;   // nothing is ever safe enough: every step activates and falls back
  cfg.csc_max_candidates = 20;
  auto agent = make_agent(cfg, 1);
  float o[2] = {0.1f, 0.2f}, a[2];
  for (int i = 0; i < 7; ++i) agent->act(o, true, a);
  EXPECT_EQ(agent->filter_activations(), 7);
  EXPECT_EQ(agent->filter_fallbacks(), 7);
  agent->act(o, false, a);   // evaluation actions are never filtered
  EXPECT_EQ(agent->filter_activations(), 7);
  cfg.csc_epsilon = 1e9;     // everything passes
  auto open = make_agent(cfg, 1);
  for (int i = 0; i < 7; ++i) open->act(o, true, a);
  EXPECT_EQ(open->filter_activations(), 0);
  // sc has no filter.
  auto sc = make_agent(test::toy_config(Algo::SC, 2, 2), 1);
  sc->act(o, true, a);
  EXPECT_EQ(sc->filter_activations(), 0);
}

TEST(RejectionFilter, BudgetRuleEpsilon) {
  AgentConfig cfg = test::toy_config(Algo::CSC, 1, 1);
  cfg.cost_limit = 25;
  cfg.gamma_cost = 0.99;
  ActorCriticAgent agent(cfg, 1);
  EXPECT_NEAR(agent.csc_epsilon(), 0.25, 1e-12);   // (1 - gamma_C)(chi - 0)
  agent.end_episode(15.0);
  EXPECT_NEAR(agent.csc_epsilon(), 0.10, 1e-12);
  agent.end_episode(95.0);                          // mean 55 > chi: clamped at epsilon_min
  EXPECT_EQ(agent.csc_epsilon(), 0.0);
}

std::string temp_path(const std::string& name) {
  return testing::TempDir() + "usc_agents_" + name + "_" + std::to_string(::getpid());
}

TEST(Checkpoint, SaveLoadContinueEqualsNotStopping) {
  for (Algo algo : {Algo::SC, Algo::CSC, Algo::USC}) {
    for (const char* noise : {"gaussian", "ou"}) {
      AgentConfig cfg = test::toy_config(algo, 2, 1);
      cfg.noise = noise;
      cfg.csc_n_actions = 3;
      auto toy = test::ToyTask{[](Rng& r, float* o) { o[0] = static_cast<float>(r.uniform(-1, 1)); o[1] = 0.5f; },
                               [](const float* o, const float* a, float& rew, float& c) {
                                 rew = -(a[0] - o[0]) * (a[0] - o[0]);
                                 c = a[0] > 0.5f ? 1.0f : 0.0f;
                               }};
      auto a = make_agent(cfg, 11);
      test::run_toy(*a, cfg, toy, 300, 1);
      const std::string path = temp_path(std::string(to_string(algo)) + noise);
      a->save(path, true);
      // Continue the original: more env steps (act + store + update), more episodes.
      auto cont = [&](Agent& ag) {
        AgentConfig c2 = cfg;
        c2.warmup_steps = 0;
        c2.update_after = 0;
        test::run_toy(ag, c2, toy, 40, 2);
      };
      cont(*a);
      auto b = make_agent(cfg, 999);   // a different seed: everything must come from the file
      b->load(path);
      EXPECT_EQ(b->replay_size(), 300);
      cont(*b);
      EXPECT_EQ(a->parameter_hash(), b->parameter_hash()) << to_string(algo) << " " << noise;
      EXPECT_EQ(a->lambda(), b->lambda());
      EXPECT_EQ(a->filter_activations(), b->filter_activations());
      std::remove(path.c_str());
    }
  }
}

TEST(Checkpoint, WithoutReplayAndErrors) {
  AgentConfig cfg = test::toy_config(Algo::USC, 2, 1);
  auto a = make_agent(cfg, 1);
  float o[2] = {0, 0}, act[1] = {0};
  for (int i = 0; i < 70; ++i) a->store(o, act, 0, 0, o, true);
  const std::string path = temp_path("noreplay");
  a->save(path, false);
  auto b = make_agent(cfg, 2);
  b->load(path);
  EXPECT_EQ(b->replay_size(), 0);
  EXPECT_EQ(a->parameter_hash(), b->parameter_hash());

  // Another network shape: one clear error naming the file and the field.
  AgentConfig other = cfg;
  other.critic_hidden = {16, 16};
  auto c = make_agent(other, 1);
  try {
    c->load(path);
    ADD_FAILURE() << "no error";
  } catch (const UscError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("critic_hidden"), std::string::npos) << m;
    EXPECT_NE(m.find("32,32"), std::string::npos) << m;
  }
  AgentConfig algo = cfg;
  algo.algo = Algo::SC;
  EXPECT_THROW(make_agent(algo, 1)->load(path), UscError);

  // Truncated and foreign files are rejected and leave the agent unchanged.
  const std::string data = read_file(path);
  write_file_atomic(path, data.substr(0, data.size() / 2));
  const uint64_t before = b->parameter_hash();
  EXPECT_THROW(b->load(path), UscError);
  EXPECT_EQ(b->parameter_hash(), before);
  // A corrupt lambda-window position is refused at load (it would index past the window later).
  std::string bad = data;
  const std::string tag = std::string("\x06\0\0\0", 4) + "lambda";
  const size_t at = bad.find(tag);
  ASSERT_NE(at, std::string::npos);
  const int64_t huge = 1 << 20;
  std::memcpy(&bad[at + tag.size() + 16], &huge, 8);   // after lambda (f64) and count (i64)
  write_file_atomic(path, bad);
  try {
    b->load(path);
    ADD_FAILURE() << "corrupt window position accepted";
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("lambda"), std::string::npos) << e.what();
  }
  write_file_atomic(path, "hello");
  EXPECT_THROW(b->load(path), UscError);
  std::remove(path.c_str());
  EXPECT_THROW(b->load(path), UscError);   // missing file
}

}  // namespace
}  // namespace usc
