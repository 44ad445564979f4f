// agent.obs_normalize (OmniSafe's obs_normalize): the networks see (s - mean) / std clipped to
// +-obs_clip, with the running statistics of the stored observations, so an affine change of the
// observations' units leaves the agent's behaviour unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "agents/actor_critic_agent.h"
#include "tests/agents/toy_tasks.h"

namespace usc {
namespace {

constexpr int kObs = 2;

// Observations in the units of `scale` and `shift`; the reward only depends on the unscaled state.
test::ToyTask scaled_task(float scale, float shift) {
  test::ToyTask t;
  t.draw_obs = [=](Rng& rng, float* o) {
    for (int i = 0; i < kObs; ++i) o[i] = scale * static_cast<float>(rng.normal()) + shift;
  };
  t.outcome = [=](const float* o, const float* a, float& r, float& c) {
    const float s = (o[0] - shift) / scale;
    r = -(a[0] - std::tanh(s)) * (a[0] - std::tanh(s));
    c = s > 0.5f ? 1.0f : 0.0f;
  };
  return t;
}

// Largest action difference between an agent trained in units (1, 0) and one trained in (100, 3), on
// the same probe states expressed in each agent's units.
float action_gap(Algo algo, bool normalise) {
  AgentConfig cfg = test::toy_config(algo, kObs, 1);
  cfg.obs_normalize = normalise;
  auto plain = make_agent(cfg, 3), scaled = make_agent(cfg, 3);
  test::run_toy(*plain, cfg, scaled_task(1.0f, 0.0f), 500, 6);
  test::run_toy(*scaled, cfg, scaled_task(100.0f, 3.0f), 500, 6);
  float gap = 0.0f;
  for (float s0 : {-1.5f, -0.3f, 0.0f, 0.4f, 1.2f}) {
    const float o1[kObs] = {s0, -s0}, o2[kObs] = {100.0f * s0 + 3.0f, -100.0f * s0 + 3.0f};
    float a1 = 0, a2 = 0;
    plain->act(o1, false, &a1);
    scaled->act(o2, false, &a2);
    gap = std::max(gap, std::abs(a1 - a2));
  }
  return gap;
}

TEST(ObsNormalize, AnAffineChangeOfUnitsLeavesTheAgentUnchanged) {
  for (Algo algo : {Algo::SC, Algo::USC}) {
    const float same = action_gap(algo, true), other = action_gap(algo, false);
    std::printf("%s: action gap %.5f normalised, %.5f raw\n", to_string(algo), same, other);
    EXPECT_LT(same, 1e-2f) << to_string(algo);   // float rounding of the two unit systems only
    // The same comparison without normalisation: the units matter (so the check above can fail).
    EXPECT_GT(other, 0.1f) << to_string(algo);
  }
}

TEST(ObsNormalize, NetworksSeeTheStandardisedObservationClipped) {
  AgentConfig cfg = test::toy_config(Algo::SC, kObs, 1);
  cfg.obs_normalize = true;
  cfg.obs_clip = 2.0;
  ActorCriticAgent agent(cfg, 4);
  // Stored observations with known mean and sample std per dimension.
  const float xs[4][kObs] = {{1, 10}, {3, 10}, {5, 14}, {7, 14}};
  const float a[1] = {0.0f}, next[kObs] = {0, 0};
  for (const auto& x : xs) agent.store(x, a, 0.0f, 0.0f, next, true);
  const double mean[kObs] = {4.0, 12.0};
  const double sd[kObs] = {std::sqrt(20.0 / 3.0), std::sqrt(16.0 / 3.0)};
  const float probe[kObs] = {6.0f, 100.0f};   // the second is far outside: clipped to +2
  Eigen::VectorXf want_in(kObs);
  for (int i = 0; i < kObs; ++i)
    want_in(i) = static_cast<float>(std::clamp((probe[i] - mean[i]) / sd[i], -2.0, 2.0));
  EXPECT_EQ(want_in(1), 2.0f);
  MlpWork w;
  agent.actor().prepare(w, 1);
  w.input().col(0) = want_in;
  agent.actor().forward(w);
  float got = 0.0f;
  agent.act(probe, false, &got);
  EXPECT_NEAR(got, w.output()(0, 0), 1e-6f);
  // The critic maps and policy queries see the same inputs.
  Eigen::MatrixXf obs(kObs, 1), act(1, 1);
  obs << probe[0], probe[1];
  act << 0.25f;
  Eigen::VectorXf qc;
  agent.cost_values(obs, act, qc);
  MlpWork cw;
  agent.cost_critic().prepare(cw, 1);
  cw.input().col(0) << want_in(0), want_in(1), 0.25f;
  agent.cost_critic().forward(cw);
  EXPECT_NEAR(qc(0), cw.output()(0, 0), 1e-6f);
  Eigen::MatrixXf pa;
  agent.policy_actions(obs, pa);
  EXPECT_NEAR(pa(0, 0), got, 1e-6f);
}

}  // namespace
}  // namespace usc
