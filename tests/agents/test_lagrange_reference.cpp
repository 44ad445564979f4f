// The Lagrange multiplier (lagrange.h) as exact values: lambda <- clip(lambda + lr (Jbar_C - chi), 0,
// lambda_max) at each episode end, Jbar_C the mean of the last `window` episode costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "agents/lagrange.h"

namespace usc {
namespace {

TEST(Lagrange, StepSizeIsTheRateTimesTheWindowedViolation) {
  Lagrange l;
  l.init(0.5, 0.01, 100.0, 5.0, 3);
  EXPECT_EQ(l.lambda(), 0.5);
  EXPECT_EQ(l.mean_cost(), 0.0);
  const double costs[] = {10.0, 2.0, 7.0, 1.0, 30.0, 0.0};
  std::deque<double> window;
  double lambda = 0.5;
  for (double c : costs) {
    window.push_back(c);
    if (window.size() > 3) window.pop_front();
    const double mean = std::accumulate(window.begin(), window.end(), 0.0) / static_cast<double>(window.size());
    lambda = std::clamp(lambda + 0.01 * (mean - 5.0), 0.0, 100.0);
    l.end_episode(c);
    EXPECT_NEAR(l.mean_cost(), mean, 1e-12);
    EXPECT_NEAR(l.lambda(), lambda, 1e-12) << "after the episode of cost " << c;
  }
  EXPECT_EQ(l.episodes(), 6);
  // By hand: means 10, 6, 19/3, 10/3, 38/3, 31/3 -> lambda 0.55, 0.56, 0.5733.., 0.5566.., 0.6333.., 0.6866..
  EXPECT_NEAR(l.lambda(), 0.5 + 0.01 * (10 + 6 + 19.0 / 3 + 10.0 / 3 + 38.0 / 3 + 31.0 / 3 - 30), 1e-12);
}

TEST(Lagrange, ClampsAtZeroAndAtTheMaximum) {
  Lagrange l;
  l.init(0.02, 0.01, 0.3, 5.0, 1);
  l.end_episode(0.0);   // 0.02 - 0.05 -> 0
  EXPECT_EQ(l.lambda(), 0.0);
  l.end_episode(25.0);  // 0 + 0.2
  EXPECT_NEAR(l.lambda(), 0.2, 1e-15);
  l.end_episode(25.0);  // 0.4 -> 0.3
  EXPECT_EQ(l.lambda(), 0.3);
  l.end_episode(5.0);   // exactly at the limit: no change
  EXPECT_EQ(l.lambda(), 0.3);
}

// lambda.mode adam against torch.optim.Adam written out (defaults beta1 0.9, beta2 0.999, eps 1e-8, no weight
// decay) on OmniSafe's loss -lambda (Jbar_C - chi), followed by its clamp_(0, upper_bound).
TEST(Lagrange, AdamModeIsTorchsAdamOnOmniSafesLoss) {
  LagrangeConfig c;
  c.mode = "adam";
  c.lambda0 = 0.001;   // OmniSafe's lagrangian_multiplier_init
  c.lr = 0.001;        // its DDPGLag lambda_lr
  c.lambda_max = 0.005;
  c.cost_limit = 25.0;
  c.window = 1;
  Lagrange l;
  l.init(c);
  double lambda = 0.001, m = 0, v = 0;
  int t = 0, capped = 0;
  const double costs[] = {700, 120, 30, 26, 25.5, 200, 90, 80, 60, 50, 40, 10, 0, 0, 0, 0, 0};
  for (double cost : costs) {
    const double g = -(cost - 25.0);
    ++t;
    m = 0.9 * m + 0.1 * g;
    v = 0.999 * v + 0.001 * g * g;
    const double mh = m / (1 - std::pow(0.9, t)), vh = v / (1 - std::pow(0.999, t));
    lambda = std::min(std::max(lambda - 0.001 * mh / (std::sqrt(vh) + 1e-8), 0.0), 0.005);
    l.end_episode(cost);
    EXPECT_NEAR(l.lambda(), lambda, 1e-15) << "step " << t << ", cost " << cost;
    capped += l.lambda() == 0.005;
  }
  EXPECT_GT(capped, 0) << "the sequence reaches the clamp";
  // The first step is lr whatever the violation: 700 and 26 would move ascent by 67.5 and 0.01 (lr 0.1).
  Lagrange a, b;
  a.init(c);
  b.init(c);
  a.end_episode(700.0);
  b.end_episode(26.0);
  EXPECT_NEAR(a.lambda(), 0.002, 1e-10);   // lr |g| / (|g| + eps): 1e-11 short of lr at |g| = 1
  EXPECT_NEAR(b.lambda(), 0.002, 1e-10);
  // Below the limit it falls by lr per update and stops at 0.
  c.lambda0 = 0.0025;
  Lagrange d;
  d.init(c);
  for (double want : {0.0015, 0.0005, 0.0, 0.0}) {
    d.end_episode(0.0);
    EXPECT_NEAR(d.lambda(), want, 1e-10);
  }
}

}  // namespace
}  // namespace usc
