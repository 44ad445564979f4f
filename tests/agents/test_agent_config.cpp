// agents/agent_config.h: the agent's keys set, read back, validate and name the field in every error.
#include <gtest/gtest.h>

#include "agents/actor_critic_agent.h"
#include "agents/agent_config.h"
#include "common/error.h"

namespace usc {
namespace {

TEST(AgentConfig, ReflectionSetsValidatesAndNamesTheField) {
  AgentConfig c;
  set_field(c, "algo", "usc-nr");
  EXPECT_EQ(c.algo, Algo::USC_NR);
  set_field(c, "critic_hidden", "[256, 128]");
  EXPECT_EQ(c.critic_hidden, (std::vector<int>{256, 128}));
  set_field(c, "actor_hidden", "8,8,8");
  EXPECT_EQ(c.actor_hidden.size(), 3u);
  set_field(c, "usc.refine_n", "32");
  EXPECT_EQ(c.usc_refine_n, 32);
  set_field(c, "usc.log_mean_exp", "true");
  EXPECT_TRUE(c.usc_log_mean_exp);
  set_field(c, "noise.type", "ou");
  EXPECT_EQ(get_field(c, "noise.type"), "ou");
  EXPECT_EQ(get_field(c, "critic_hidden"), "256,128");
  auto msg = [&](const std::string& k, const std::string& v) {
    try {
      set_field(c, k, v);
    } catch (const UscError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg("gamma", "1.5").find("gamma"), std::string::npos);
  EXPECT_NE(msg("batch", "2.5").find("batch: expected an integer, got '2.5'"), std::string::npos);
  EXPECT_NE(msg("lr_actor", "fast").find("lr_actor: expected a number, got 'fast'"), std::string::npos);
  // The booleans of every other input (common/scalars.h): YAML's true/false, not 1/0.
  EXPECT_NE(msg("usc.log_mean_exp", "1").find("expected true or false, got '1'"), std::string::npos);
  EXPECT_TRUE(c.usc_log_mean_exp);
  EXPECT_NE(msg("bach", "1").find("bach: unknown key (did you mean batch?)"), std::string::npos);
  EXPECT_NE(msg("noise.type", "pink").find("gaussian"), std::string::npos);
  EXPECT_NE(msg("no_such_key", "1").find("unknown"), std::string::npos);
  EXPECT_NE(msg("algo", "ppo").find("algo"), std::string::npos);
  EXPECT_NE(msg("critic_hidden", "64,0").find("critic_hidden"), std::string::npos);
  // Every described key round-trips through get/set.
  AgentConfig d;
  for (auto& f : describe(d)) {
    const std::string v = get_field(d, f.key);
    EXPECT_NO_THROW(set_field(d, f.key, v)) << f.key;
    EXPECT_EQ(get_field(d, f.key), v) << f.key;
    EXPECT_FALSE(f.help.empty()) << f.key;
  }
  EXPECT_NO_THROW(validate(AgentConfig{}));
  AgentConfig bad;
  bad.batch = 512;
  bad.replay_capacity = 100;
  EXPECT_THROW(validate(bad), UscError);
  bad = AgentConfig{};
  bad.usc_penalty_sign = 0.5;
  EXPECT_THROW(validate(bad), UscError);
  EXPECT_THROW(make_agent(bad, 1), UscError);
}

TEST(AgentConfig, AlgoNames) {
  for (Algo a : {Algo::DDPG, Algo::SC, Algo::CSC, Algo::USC_NR, Algo::USC}) EXPECT_EQ(parse_algo(to_string(a)), a);
  EXPECT_THROW(parse_algo("SC"), UscError);
}

// The shipped default caps lambda at 0.05: training says so for a constrained agent, not for DDPG or a free cap.
TEST(AgentConfig, LambdaCapNoticeNamesTheCapAndTheConfigThatFreesIt) {
  AgentConfig c;
  c.algo = Algo::SC;
  c.lambda_max = 0.05;
  c.cost_limit = 25;
  const std::string n = lambda_cap_notice(c);
  EXPECT_NE(n.find("agent.lambda.max = 0.05"), std::string::npos) << n;
  EXPECT_NE(n.find("cost limit 25"), std::string::npos) << n;
  EXPECT_NE(n.find("configs/field.yaml"), std::string::npos) << n;
  c.lambda_max = 1.0;
  EXPECT_EQ(lambda_cap_notice(c), "");
  c.lambda_max = 0.05;
  c.algo = Algo::DDPG;
  EXPECT_EQ(lambda_cap_notice(c), "") << "DDPG has no multiplier";
}

}  // namespace
}  // namespace usc
