#include "agents/lagrange.h"

#include <algorithm>

namespace usc {

void Lagrange::init(double lambda0, double lr, double lambda_max, double cost_limit, int window) {
  lambda_ = lambda0;
  lr_ = lr;
  max_ = lambda_max;
  limit_ = cost_limit;
  ring_.assign(static_cast<size_t>(std::max(1, window)), 0.0);
  count_ = pos_ = 0;
}

double Lagrange::mean_cost() const {
  const int n = std::min<int>(count_, static_cast<int>(ring_.size()));
  if (n == 0) return 0.0;
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += ring_[i];
  return s / n;
}

void Lagrange::end_episode(double episode_cost) {
  ring_[pos_] = episode_cost;
  pos_ = (pos_ + 1) % static_cast<int>(ring_.size());
  ++count_;
  lambda_ = std::clamp(lambda_ + lr_ * (mean_cost() - limit_), 0.0, max_);
}

}  // namespace usc
