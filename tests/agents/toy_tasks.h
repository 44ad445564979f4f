#pragma once
// Tiny continuous tasks for agent tests (no env code in agents tests). One-step episodes: every
// transition is terminal, so Q is the immediate reward/cost and learning is fast.
#include <Eigen/Core>

#include <functional>

#include "agents/actor_critic_agent.h"
#include "agents/agent_config.h"

namespace usc::test {

inline AgentConfig toy_config(Algo algo, int obs, int act) {
  AgentConfig c;
  c.algo = algo;
  c.obs_dim = obs;
  c.act_dim = act;
  c.actor_hidden = {32, 32};
  c.critic_hidden = {32, 32};
  c.batch = 64;
  c.replay_capacity = 20000;
  c.warmup_steps = 200;
  c.update_after = 200;
  c.lr_actor = 1e-3;
  c.lr_critic = 2e-3;
  c.noise_sigma = 0.2;
  return c;
}

// The training loop contract in miniature: warm-up random actions, then act + store + update.
// step(obs, action, reward, cost); obs_fn(rng) draws the (one-step) episode's state.
struct ToyTask {
  std::function<void(Rng&, float*)> draw_obs;
  std::function<void(const float*, const float*, float&, float&)> outcome;   // obs, action -> r, c
};

inline void run_toy(Agent& agent, const AgentConfig& cfg, const ToyTask& task, int steps, uint64_t seed) {
  Rng env_rng(seed, 99);
  std::vector<float> obs(cfg.obs_dim), next(cfg.obs_dim, 0.0f), act(cfg.act_dim);
  for (int t = 0; t < steps; ++t) {
    agent.begin_episode();
    task.draw_obs(env_rng, obs.data());
    if (t < cfg.warmup_steps) agent.random_action(act.data());
    else agent.act(obs.data(), true, act.data());
    float r = 0, c = 0;
    task.outcome(obs.data(), act.data(), r, c);
    agent.store(obs.data(), act.data(), r, c, next.data(), true);
    agent.end_episode(c);
    if (t >= cfg.update_after && agent.replay_size() >= cfg.batch)
      for (int k = 0; k < cfg.updates_per_step; ++k) agent.update();
  }
}

}  // namespace usc::test
