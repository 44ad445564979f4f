#pragma once
// Central finite-difference check of an analytic gradient on float32 parameters.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/rng.h"

namespace usc::test {

// loss(): evaluates the loss at the current contents of `params` (no gradient). Checks `count` random
// coordinates plus three random directions. Tolerance: |fd - an| <= atol + rtol * max(|fd|, |an|).
// max_kinks: coordinates allowed to miss because a ReLU pre-activation lies within h of zero (a
// wrong formula moves most coordinates, a kink one or two).
inline void expect_gradient_matches(Eigen::VectorXf& params, const Eigen::VectorXf& analytic,
                                    const std::function<double()>& loss, int count = 60, double h = 2e-3,
                                    double rtol = 2e-2, double atol = 2e-4, uint64_t seed = 7, int max_kinks = 0) {
  ASSERT_EQ(params.size(), analytic.size());
  Rng rng(seed);
  int checked = 0, misses = 0;
  for (int c = 0; c < count; ++c) {
    const int i = static_cast<int>(rng.below(params.size()));
    const float keep = params(i);
    params(i) = keep + static_cast<float>(h);
    const double lp = loss();
    params(i) = keep - static_cast<float>(h);
    const double lm = loss();
    params(i) = keep;
    const double fd = (lp - lm) / (2 * h);
    const double an = analytic(i);
    const bool ok = std::abs(fd - an) <= atol + rtol * std::max(std::abs(fd), std::abs(an));
    if (!ok && ++misses > max_kinks) {
      EXPECT_NEAR(fd, an, atol + rtol * std::max(std::abs(fd), std::abs(an))) << "parameter " << i;
    }
    ++checked;
  }
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXf v(params.size());
    for (int i = 0; i < v.size(); ++i) v(i) = static_cast<float>(rng.normal());
    v /= v.norm();
    const Eigen::VectorXf keep = params;
    params = keep + static_cast<float>(h) * v;
    const double lp = loss();
    params = keep - static_cast<float>(h) * v;
    const double lm = loss();
    params = keep;
    const double fd = (lp - lm) / (2 * h);
    const double an = analytic.dot(v);
    EXPECT_NEAR(fd, an, atol + rtol * std::max(std::abs(fd), std::abs(an))) << "direction " << d;
  }
  EXPECT_GT(checked, 0);
}

inline Eigen::MatrixXf random_matrix(Rng& rng, int r, int c, double scale = 1.0) {
  Eigen::MatrixXf m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = static_cast<float>(scale * rng.normal());
  return m;
}

}  // namespace usc::test
