#include "agents/nn/adam.h"

#include <cmath>

namespace usc {

void Adam::step(Eigen::VectorXf& params, const Eigen::VectorXf& grads) {
  ++t;
  const double bc1 = 1.0 - std::pow(static_cast<double>(beta1), static_cast<double>(t));
  const double bc2 = 1.0 - std::pow(static_cast<double>(beta2), static_cast<double>(t));
  const float step = static_cast<float>(lr / bc1);
  const float inv_sqrt_bc2 = static_cast<float>(1.0 / std::sqrt(bc2));
  m.array() = beta1 * m.array() + (1.0f - beta1) * grads.array();
  v.array() = beta2 * v.array() + (1.0f - beta2) * grads.array().square();
  params.array() -= step * m.array() / (v.array().sqrt() * inv_sqrt_bc2 + eps);
}

}  // namespace usc
