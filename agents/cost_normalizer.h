#pragma once
// OmniSafe's cost normalisation (agent.cost_normalize; omnisafe/common/normalizer.py behind the
// CostNormalize wrapper): each per-step cost joins the running mean and sample variance of every cost
// seen so far, then is stored as (c - mean) / max(std, 0.01), clipped to +-clip; the first cost is stored
// as it is. Only the replay's cost changes: episode costs, chi and the multiplier's signal stay raw.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace usc {

struct CostNormalizer {
  int64_t n = 0;
  double mean = 0.0, m2 = 0.0;   // Welford: m2 = sum of squared deviations
  double clip = 5.0;

  float normalize(float cost) {
    const double c = cost;
    ++n;
    const double d = c - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (c - mean);
    if (n <= 1) return cost;
    const double std = std::max(std::sqrt(m2 / static_cast<double>(n - 1)), 1e-2);
    return static_cast<float>(std::clamp((c - mean) / std, -clip, clip));
  }
};

}  // namespace usc
