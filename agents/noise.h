#pragma once
// Exploration noise: i.i.d. Gaussian N(0, sigma^2) or Ornstein-Uhlenbeck
// x <- x + theta (0 - x) dt + sigma sqrt(dt) N(0, 1), independent per action dimension.
#include <Eigen/Core>

#include <string>

#include "common/rng.h"

namespace usc {

class ActionNoise {
 public:
  void init(const std::string& type, int dim, double sigma, double theta, double dt);
  void reset() { x_.setZero(); }                  // episode start
  void add(Rng& rng, float* action);              // action += noise (not clipped)
  bool is_ou() const { return ou_; }
  Eigen::VectorXf& state() { return x_; }
  const Eigen::VectorXf& state() const { return x_; }

 private:
  bool ou_ = false;
  double sigma_ = 0.1, theta_ = 0.15, dt_ = 1e-2;
  Eigen::VectorXf x_;
};

}  // namespace usc
