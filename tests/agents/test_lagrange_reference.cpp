// The Lagrange multiplier (lagrange.h) as exact values: lambda <- clip(lambda + lr (Jbar_C - chi), 0,
// lambda_max) at each episode end, Jbar_C the mean of the last `window` episode costs.
#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace usc
