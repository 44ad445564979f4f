#pragma once
// Adam (PyTorch's update rule, no weight decay) on a flat parameter vector. Moments are sized once.
#include <Eigen/Core>

#include <cstdint>

namespace usc {

struct Adam {
  float lr = 1e-3f, beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f;
  Eigen::VectorXf m, v;
  int64_t t = 0;

  void init(int n, float learning_rate) {
    lr = learning_rate;
    m = Eigen::VectorXf::Zero(n);
    v = Eigen::VectorXf::Zero(n);
    t = 0;
  }
  // p <- p - lr/(1-b1^t) * m / (sqrt(v)/sqrt(1-b2^t) + eps)
  void step(Eigen::VectorXf& params, const Eigen::VectorXf& grads);
};

}  // namespace usc
