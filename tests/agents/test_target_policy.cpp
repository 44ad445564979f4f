// Tests agent.target_policy: the critics' targets take the action at s' from the target actor (default) or
// from the current actor (OmniSafe's off-policy DDPG). With tau = 1 the target actor equals the actor after
// every update, so both settings train identically; with a slow target they part from the second update.
#include <gtest/gtest.h>

#include "agents/actor_critic_agent.h"
#include "common/rng.h"

namespace usc {
namespace {

AgentConfig small(const std::string& policy, double tau) {
  AgentConfig c;
  c.algo = Algo::SC;
  c.obs_dim = 3;
  c.act_dim = 2;
  c.actor_hidden = {8};
  c.critic_hidden = {8};
  c.batch = 16;
  c.replay_capacity = 64;
  c.tau = tau;
  c.target_policy = policy;
  return c;
}

// The parameter hash after each of `updates` updates on the same stored transitions.
std::vector<uint64_t> trace(const AgentConfig& c, int updates) {
  ActorCriticAgent a(c, 5);
  Rng rng(9, 0);
  for (int i = 0; i < 32; ++i) {
    float obs[3], act[2], next[3];
    for (float& v : obs) v = static_cast<float>(rng.uniform(-1, 1));
    for (float& v : act) v = static_cast<float>(rng.uniform(-1, 1));
    for (float& v : next) v = static_cast<float>(rng.uniform(-1, 1));
    a.store(obs, act, static_cast<float>(rng.uniform(0, 1)), i % 3 == 0 ? 1.f : 0.f, next, false);
  }
  std::vector<uint64_t> h;
  for (int u = 0; u < updates; ++u) {
    a.update();
    h.push_back(a.parameter_hash());
  }
  return h;
}

TEST(TargetPolicy, CurrentActorEqualsTheTargetActorOnlyWhenTheTargetFollowsAtOnce) {
  EXPECT_EQ(trace(small("current", 1.0), 5), trace(small("target", 1.0), 5)) << "tau = 1: pibar = pi at every update";
  const auto cur = trace(small("current", 0.005), 3), targ = trace(small("target", 0.005), 3);
  EXPECT_EQ(cur[0], targ[0]) << "first update: the target actor is still the initial actor";
  EXPECT_NE(cur[1], targ[1]) << "second update: pi(s') and pibar(s') differ";
}

TEST(TargetPolicy, ABadChoiceIsOneClearError) {
  AgentConfig c;
  try {
    set_field(c, "target_policy", "online");
    ADD_FAILURE() << "accepted 'online'";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("target_policy: 'online' is not a valid choice (valid: target, current)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace usc
