#include "agents/rejection_filter.h"

#include <algorithm>
#include <cmath>

namespace usc {

void RejectionFilter::prepare(const Mlp& qc, int obs_dim, int act_dim, int chunk) {
  obs_dim_ = obs_dim;
  act_dim_ = act_dim;
  chunk_ = std::max(1, chunk);
  qc.prepare(one_, 1);
  qc.prepare(many_, chunk_);
  best_.setZero(act_dim);
}

FilterResult RejectionFilter::choose(const Mlp& qc, const float* obs, const float* pi, const float* first,
                                     double sigma0, double growth, int max_candidates, double eps, Rng& rng,
                                     float* out) {
  FilterResult r;
  const Eigen::Map<const Eigen::VectorXf> s(obs, obs_dim_);
  one_.input().col(0).head(obs_dim_) = s;
  one_.input().col(0).tail(act_dim_) = Eigen::Map<const Eigen::VectorXf>(first, act_dim_);
  qc.forward(one_);
  float best_q = one_.output()(0, 0);
  best_ = one_.input().col(0).tail(act_dim_);
  if (best_q <= eps || max_candidates <= 1) {
    r.q_cost = best_q;
    r.fallback = best_q > eps;
    r.activated = r.fallback;
    std::copy(best_.data(), best_.data() + act_dim_, out);
    return r;
  }
  r.activated = true;
  for (int c = 0; c < chunk_; ++c) many_.input().col(c).head(obs_dim_) = s;
  int tried = 1;
  double sigma = sigma0;
  while (tried < max_candidates) {
    const int n = std::min(chunk_, max_candidates - tried);
    for (int c = 0; c < n; ++c)
      for (int d = 0; d < act_dim_; ++d)
        many_.input()(obs_dim_ + d, c) = static_cast<float>(std::clamp(pi[d] + sigma * rng.normal(), -1.0, 1.0));
    qc.forward(many_);
    for (int c = 0; c < n; ++c) {
      const float q = many_.output()(0, c);
      if (q <= eps) {
        r.q_cost = q;
        const auto a = many_.input().col(c).tail(act_dim_);
        std::copy(a.data(), a.data() + act_dim_, out);
        return r;
      }
      if (q < best_q) { best_q = q; best_ = many_.input().col(c).tail(act_dim_); }
    }
    tried += n;
    sigma *= growth;
  }
  r.fallback = true;
  r.q_cost = best_q;
  std::copy(best_.data(), best_.data() + act_dim_, out);
  return r;
}

}  // namespace usc
