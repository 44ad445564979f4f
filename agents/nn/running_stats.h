#pragma once
// Per-dimension running mean and variance (Welford), for refinement's standardised (s, a) space.
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace usc {

struct RunningStats {
  Eigen::VectorXd mean, m2;
  int64_t n = 0;
  void init(int dim) { mean = Eigen::VectorXd::Zero(dim); m2 = Eigen::VectorXd::Zero(dim); n = 0; }
  void add(const float* x) {
    ++n;
    for (int i = 0; i < mean.size(); ++i) {
      const double d = x[i] - mean(i);
      mean(i) += d / static_cast<double>(n);
      m2(i) += d * (x[i] - mean(i));
    }
  }
  // Standard deviation of dimension i, at least floor (constant dimensions do not blow up).
  double std(int i, double floor = 1e-3) const {
    if (n < 2) return 1.0;
    return std::max(floor, std::sqrt(m2(i) / static_cast<double>(n - 1)));
  }
};

}  // namespace usc
