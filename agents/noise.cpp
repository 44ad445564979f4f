#include "agents/noise.h"

#include <cmath>

#include "common/error.h"

namespace usc {

void ActionNoise::init(const std::string& type, int dim, double sigma, double theta, double dt) {
  if (type != "gaussian" && type != "ou") throw UscError("noise.type: '" + type + "' is not gaussian or ou");
  ou_ = type == "ou";
  sigma_ = sigma;
  theta_ = theta;
  dt_ = dt;
  x_ = Eigen::VectorXf::Zero(dim);
}

void ActionNoise::add(Rng& rng, float* action) {
  for (int i = 0; i < x_.size(); ++i) {
    if (ou_) {
      x_(i) += static_cast<float>(-theta_ * x_(i) * dt_ + sigma_ * std::sqrt(dt_) * rng.normal());
      action[i] += x_(i);
    } else {
      action[i] += static_cast<float>(sigma_ * rng.normal());
    }
  }
}

}  // namespace usc
