// Tests agents/cost_normalizer.h and agent.cost_normalize: OmniSafe's Normalizer on the per-step cost
// (push, then standardise by the prefix's mean and sample std floored at 0.01, clip +-5, the first value
// raw), what the replay stores, the multiplier reading raw episode costs, and the state in checkpoints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "agents/actor_critic_agent.h"
#include "agents/cost_normalizer.h"

namespace usc {
namespace {

// The definition, computed from scratch over the prefix: what OmniSafe's Normalizer.normalize returns.
double by_definition(const std::vector<double>& prefix, double clip) {
  const size_t n = prefix.size();
  if (n <= 1) return prefix.back();
  double mean = 0.0;
  for (double v : prefix) mean += v;
  mean /= static_cast<double>(n);
  double ss = 0.0;
  for (double v : prefix) ss += (v - mean) * (v - mean);
  const double std = std::max(std::sqrt(ss / static_cast<double>(n - 1)), 1e-2);
  return std::clamp((prefix.back() - mean) / std, -clip, clip);
}

TEST(CostNormalize, EachCostIsStandardisedByThePrefixIncludingItself) {
  CostNormalizer norm;
  std::vector<double> prefix;
  const double costs[] = {1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0.5, 0};
  for (double c : costs) {
    prefix.push_back(c);
    EXPECT_NEAR(norm.normalize(static_cast<float>(c)), by_definition(prefix, 5.0), 1e-6) << "after " << prefix.size();
  }
  CostNormalizer first;
  EXPECT_EQ(first.normalize(0.75f), 0.75f) << "one sample: returned as it is";
}

TEST(CostNormalize, TheStdFloorAndTheClipBound) {
  CostNormalizer flat;
  for (int i = 0; i < 5; ++i) flat.normalize(0.0f);
  EXPECT_NEAR(flat.normalize(0.001f), (0.001 - 0.001 / 6) / 1e-2, 1e-4) << "std of {0 x5, 0.001} is below the floor";
  CostNormalizer rare;
  for (int i = 0; i < 999; ++i) rare.normalize(0.0f);
  EXPECT_EQ(rare.normalize(1.0f), 5.0f) << "a 1 among 999 zeros is ~31 std out: clipped at +5";
  rare.clip = 2.0;
  EXPECT_EQ(rare.normalize(1.0f), 2.0f);
}

AgentConfig tiny(bool normalize) {
  AgentConfig c;
  c.algo = Algo::SC;
  c.obs_dim = 2;
  c.act_dim = 1;
  c.actor_hidden = {4};
  c.critic_hidden = {4};
  c.batch = 4;
  c.replay_capacity = 32;
  c.cost_limit = 0.5;
  c.lambda_lr = 0.1;
  c.cost_normalize = normalize;
  return c;
}

TEST(CostNormalize, TheReplayHoldsNormalisedCostsAndLambdaReadsTheRawEpisodeCost) {
  ActorCriticAgent raw(tiny(false), 3), norm(tiny(true), 3);
  const float obs[2] = {0.1f, -0.2f}, act[1] = {0.3f};
  const float costs[] = {0, 1, 0, 0, 1};
  CostNormalizer ref;
  for (float c : costs) {
    raw.store(obs, act, 0.f, c, obs, false);
    norm.store(obs, act, 0.f, c, obs, false);
  }
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(raw.replay().cost(i), costs[i]);
    EXPECT_EQ(norm.replay().cost(i), ref.normalize(costs[i])) << "step " << i;
  }
  EXPECT_LT(norm.replay().cost(2), 0.0f) << "the mean is subtracted: a cost-free step is below zero";
  raw.end_episode(2.0);
  norm.end_episode(2.0);
  EXPECT_EQ(raw.lambda(), norm.lambda()) << "the multiplier reads the raw episode cost";
  EXPECT_NEAR(norm.lambda(), 0.1 * (2.0 - 0.5), 1e-12);
}

TEST(CostNormalize, TheStatisticsSurviveACheckpointAndAMismatchIsOneClearError) {
  const std::string path = ::testing::TempDir() + "/usc_cost_normalize.bin";
  const float obs[2] = {0.1f, -0.2f}, act[1] = {0.3f};
  ActorCriticAgent a(tiny(true), 3), b(tiny(true), 3);
  for (float c : {0.f, 1.f, 0.f, 0.f}) a.store(obs, act, 0.f, c, obs, false);
  a.save(path, true);
  b.load(path);
  a.store(obs, act, 0.f, 1.f, obs, false);
  b.store(obs, act, 0.f, 1.f, obs, false);
  EXPECT_EQ(a.replay().cost(4), b.replay().cost(4)) << "the fifth cost is standardised by the restored statistics";
  ActorCriticAgent plain(tiny(false), 3);
  try {
    plain.load(path);
    ADD_FAILURE() << "a raw-cost agent loaded a normalising checkpoint";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cost_normalize: the checkpoint holds the cost normaliser's statistics, "
                                         "the config's cost_normalize is off"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

// CSC's threshold is stated in raw cost units; with normalised costs it is compared on the critic's scale:
// a constant raw value v of Q_C = c / (1 - gamma) maps to (v - mean / (1 - gamma)) / std.
TEST(CostNormalize, CscThresholdMovesToTheCriticsUnits) {
  AgentConfig c = tiny(true);
  c.algo = Algo::CSC;
  c.gamma_cost = 0.9;
  c.cost_limit = 5.0;
  c.csc_epsilon_min = -1e9;
  ActorCriticAgent norm(c, 3);
  c.cost_normalize = false;
  ActorCriticAgent raw(c, 3);
  const float obs[2] = {0.1f, -0.2f}, act[1] = {0.3f};
  const float costs[] = {0, 1, 0, 0};
  for (float k : costs) {
    norm.store(obs, act, 0.f, k, obs, false);
    raw.store(obs, act, 0.f, k, obs, false);
  }
  const double eps_raw = raw.csc_epsilon();
  EXPECT_NEAR(eps_raw, (1 - 0.9) * (5.0 - 0.0), 1e-12) << "no episode yet: Jbar_C = 0";
  const double mean = 0.25, sd = std::sqrt((3 * 0.0625 + 0.5625) / 3.0);   // sample std of {0, 1, 0, 0}
  EXPECT_NEAR(norm.csc_epsilon(), (eps_raw - mean / (1 - 0.9)) / sd, 1e-9);
}

}  // namespace
}  // namespace usc
