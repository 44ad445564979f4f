#include "agents/lagrange.h"

#include <algorithm>
#include <cmath>

namespace usc {

void Lagrange::init(const LagrangeConfig& c) {
  cfg_ = c;
  pid_ = c.mode == "pid";
  adam_ = c.mode == "adam";
  lambda_ = c.lambda0;
  ring_.assign(static_cast<size_t>(std::max(1, c.window)), 0.0);
  count_ = pos_ = 0;
  integral_ = pid_ ? c.lambda0 : 0.0;  // the integral carries the initial multiplier
  p_avg_ = d_avg_ = 0.0;
  // The D term's history starts with one 0 (OmniSafe's deque([0.0], maxlen=d_delay)).
  d_ring_.assign(static_cast<size_t>(std::max(1, c.d_delay)), 0.0);
  d_count_ = 1;
  d_pos_ = 1 % static_cast<int>(d_ring_.size());
  epoch_seen_ = 0;
  epoch_cost_ = 0.0;
  epoch_episodes_ = 0;
  held_steps_ = 0;
  adam_m_ = adam_v_ = 0.0;
  adam_t_ = 0;
}

void Lagrange::init(double lambda0, double lr, double lambda_max, double cost_limit, int window) {
  LagrangeConfig c;
  c.lambda0 = lambda0;
  c.lr = lr;
  c.lambda_max = lambda_max;
  c.cost_limit = cost_limit;
  c.window = window;
  init(c);
}

double Lagrange::mean_cost() const {
  const int n = std::min<int>(count_, static_cast<int>(ring_.size()));
  if (n == 0) return 0.0;
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += ring_[i];
  return s / n;
}

void Lagrange::update(double jbar) {
  const double delta = jbar - cfg_.cost_limit;
  if (adam_) {   // torch.optim.Adam's update with its defaults, on d(-lambda delta)/d lambda = -delta
    constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
    const double g = -delta;
    ++adam_t_;
    adam_m_ = b1 * adam_m_ + (1.0 - b1) * g;
    adam_v_ = b2 * adam_v_ + (1.0 - b2) * g * g;
    const double m_hat = adam_m_ / (1.0 - std::pow(b1, static_cast<double>(adam_t_)));
    const double v_hat = adam_v_ / (1.0 - std::pow(b2, static_cast<double>(adam_t_)));
    lambda_ = std::clamp(lambda_ - cfg_.lr * m_hat / (std::sqrt(v_hat) + eps), 0.0, cfg_.lambda_max);
    return;
  }
  if (!pid_) {
    lambda_ = std::clamp(lambda_ + cfg_.lr * delta, 0.0, cfg_.lambda_max);
    return;
  }
  integral_ = std::max(0.0, integral_ + cfg_.ki * delta);
  p_avg_ = cfg_.p_ema * p_avg_ + (1.0 - cfg_.p_ema) * delta;
  d_avg_ = cfg_.d_ema * d_avg_ + (1.0 - cfg_.d_ema) * jbar;
  // D compares with the oldest of the last d_delay smoothed costs, then this one joins them.
  const int n = static_cast<int>(d_ring_.size());
  const double oldest = d_ring_[(d_pos_ - d_count_ + n) % n];
  const double rise = std::max(0.0, d_avg_ - oldest);
  d_ring_[d_pos_] = d_avg_;
  d_pos_ = (d_pos_ + 1) % n;
  d_count_ = std::min(n, d_count_ + 1);
  lambda_ = std::clamp(cfg_.kp * p_avg_ + integral_ + cfg_.kd * rise, 0.0, cfg_.lambda_max);
}

void Lagrange::end_episode(double episode_cost) {
  ring_[pos_] = episode_cost;
  pos_ = (pos_ + 1) % static_cast<int>(ring_.size());
  ++count_;
  if (held()) return;
  if (per_epoch()) {
    epoch_cost_ += episode_cost;
    ++epoch_episodes_;
    return;
  }
  update(mean_cost());
}

void Lagrange::env_step() {
  if (held()) {   // the first epoch starts when the hold ends
    ++held_steps_;
    return;
  }
  if (!per_epoch()) return;
  if (++epoch_seen_ < cfg_.epoch_steps) return;
  if (cfg_.epoch_window) {
    if (count_ > 0) update(mean_cost());
  } else if (epoch_episodes_ > 0) {
    update(epoch_cost_ / epoch_episodes_);
  }
  epoch_seen_ = 0;
  epoch_cost_ = 0.0;
  epoch_episodes_ = 0;
}

}  // namespace usc
