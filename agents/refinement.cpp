#include "agents/refinement.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace usc {

double refinement_loss(Mlp& q, MlpWork& sub, const Eigen::RowVectorXf& y, MlpWork* pool,
                       const Eigen::RowVectorXf* q_prev, double beta, bool grad) {
  const int n = sub.cols;
  q.forward(sub);
  const auto e = sub.output().row(0) - y;
  double loss = static_cast<double>(e.squaredNorm()) / n;
  if (grad) {
    sub.output_grad().row(0) = e * (2.0f / n);
    q.backward(sub, false);
  }
  if (pool != nullptr && beta > 0.0) {
    const int B = pool->cols;
    q.forward(*pool);
    const auto d = pool->output().row(0) - *q_prev;
    loss += beta * static_cast<double>(d.squaredNorm()) / B;
    if (grad) {
      pool->output_grad().row(0) = d * static_cast<float>(2.0 * beta / B);
      q.backward(*pool, false);
    }
  }
  return loss;
}

void Refiner::prepare(const Mlp& q, const AgentConfig& cfg, int batch) {
  obs_dim_ = cfg.obs_dim;
  n_ = std::min(cfg.usc_refine_n, batch);
  k_ = cfg.usc_refine_k;
  beta_ = cfg.usc_refine_beta;
  rho_ = cfg.usc_refine_rho;
  rho_relative_ = cfg.usc_refine_rho_scale == "critic";
  kappa_ = cfg.usc_kappa;
  backtracks_ = cfg.usc_refine_backtracks;
  steps_ = cfg.usc_refine_steps;
  const int n = std::max(1, n_);
  q.prepare(pool_, batch);
  const int trust_cols = cfg.usc_refine_pool == "replay" ? usc_pool_size(cfg) : batch;
  q.prepare(st_, std::max(0, n_) + trust_cols);
  q_prev_t_.setZero(trust_cols);
  q.prepare(sub_, n);
  q_prev_.setZero(batch);
  y_.setZero(n);
  theta_prev_.setZero(q.num_params());
  zc_.setZero(q.in_dim(), batch);
  zu_.setZero(q.in_dim(), n);
  dots_.setZero(n, batch);
  znorm_c_.setZero(batch);
  znorm_u_.setZero(n);
  order_.resize(batch);
  top_.reserve(n_);
  cand_.reserve(batch);
  confident_.assign(batch, 0);
  med_.resize(batch);
  nn_d_.resize(k_);
  nn_i_.resize(k_);
  mean_f_.setZero(obs_dim_);
  inv_std_f_.setOnes(obs_dim_);
  if (cfg.usc_refine_pool == "replay") {
    q.prepare(kw_, usc_pool_size(cfg));
    u_.setZero(batch);
  }
}

void Refiner::run_replay(Mlp& q, Adam& opt, const ConstMatRef& K_inputs, const ConstMatRef& X,
                         const RunningStats& obs_stats, UpdateStats& stats) {
  // Unit-upstream passes of both sets on the critic as it is after its TD step.
  kw_.input() = K_inputs;
  q.unit_upstream(kw_);
  inf_.build(q, kw_, kw_.cols, kappa_);
  pool_.input() = X;
  q.unit_upstream(pool_);
  inf_.query(q, kw_, pool_, static_cast<int>(X.cols()), u_);
  if (n_ <= 0) { stats.refined = 0; return; }
  q_prev_ = pool_.output().row(0);     // the forwards above: Q_prev of the pool
  q_prev_t_ = kw_.output().row(0);     // and of the trust set
  // The trust region holds the critic on the penalty sub-batch (i.i.d. training samples): a pass over
  // the whole pool per backtracking step would cost more than the update itself.
  refine(q, opt, X, u_, K_inputs, obs_stats, stats);
}

double Refiner::mean_deviation(const Mlp& q) {
  q.forward(st_);   // its input is [refined samples | trust set] since refine() set it
  const int t = static_cast<int>(q_prev_t_.size());
  return static_cast<double>((st_.output().row(0).tail(t) - q_prev_t_).squaredNorm()) / t;
}

void Refiner::run(Mlp& q, Adam& opt, const ConstMatRef& X, const Eigen::VectorXf& u,
                  const RunningStats& obs_stats, UpdateStats& stats) {
  if (n_ <= 0) { stats.refined = 0; return; }
  pool_.input() = X;
  q.forward(pool_);
  q_prev_ = pool_.output().row(0);
  q_prev_t_ = q_prev_;   // the batch pool is its own trust set
  refine(q, opt, X, u, X, obs_stats, stats);
}

void Refiner::refine(Mlp& q, Adam& opt, const ConstMatRef& X, const Eigen::VectorXf& u, const ConstMatRef& T,
                     const RunningStats& obs_stats, UpdateStats& stats) {
  const int B = static_cast<int>(X.cols()), Tn = static_cast<int>(T.cols());
  theta_prev_ = q.params();

  // Top-n by u (ties by index, deterministic) and the confident set below the median.
  std::iota(order_.begin(), order_.end(), 0);
  std::partial_sort(order_.begin(), order_.begin() + n_, order_.end(),
                    [&](int a, int b) { return u(a) > u(b) || (u(a) == u(b) && a < b); });
  top_.assign(order_.begin(), order_.begin() + n_);
  for (int i = 0; i < B; ++i) med_[i] = u(i);
  std::nth_element(med_.begin(), med_.begin() + (B - 1) / 2, med_.end());
  const float median = med_[(B - 1) / 2];
  for (int i = 0; i < B; ++i) confident_[i] = u(i) <= median;
  for (int i : top_) confident_[i] = 0;
  cand_.clear();
  for (int i = 0; i < B; ++i)
    if (confident_[i]) cand_.push_back(i);   // in index order: ties in distance go to the lower index
  const int nc = static_cast<int>(cand_.size());

  // Standardised joint space, for the refined samples and the confident candidates only.
  for (int r = 0; r < obs_dim_; ++r) {
    mean_f_(r) = static_cast<float>(obs_stats.n > 0 ? obs_stats.mean(r) : 0.0);
    inv_std_f_(r) = static_cast<float>(1.0 / obs_stats.std(r));
  }
  const int act_rows = static_cast<int>(X.rows()) - obs_dim_;
  auto standardise = [&](int j, Eigen::MatrixXf& z, int c) {
    z.col(c).head(obs_dim_) = ((X.col(j).head(obs_dim_) - mean_f_).array() * inv_std_f_.array()).matrix();
    z.col(c).tail(act_rows) = X.col(j).tail(act_rows);
  };
  for (int a = 0; a < n_; ++a) standardise(top_[a], zu_, a);
  for (int c = 0; c < nc; ++c) standardise(cand_[c], zc_, c);
  const auto zc = zc_.leftCols(nc);
  const auto dots = dots_.leftCols(nc);
  dots_.leftCols(nc).noalias() = zu_.transpose() * zc;
  znorm_u_ = zu_.colwise().squaredNorm().transpose();
  znorm_c_.head(nc) = zc.colwise().squaredNorm().transpose();

  // Targets from the k nearest confident neighbours, inverse-distance weighted.
  double gap_before = 0.0;
  for (int a = 0; a < n_; ++a) {
    const int i = top_[a];
    int found = 0;
    for (int c = 0; c < nc; ++c) {
      const float d2 = std::max(0.0f, znorm_u_(a) + znorm_c_(c) - 2.0f * dots(a, c));
      if (found < k_) {
        int p = found++;
        while (p > 0 && nn_d_[p - 1] > d2) { nn_d_[p] = nn_d_[p - 1]; nn_i_[p] = nn_i_[p - 1]; --p; }
        nn_d_[p] = d2;
        nn_i_[p] = cand_[c];
      } else if (d2 < nn_d_[k_ - 1]) {
        int p = k_ - 1;
        while (p > 0 && nn_d_[p - 1] > d2) { nn_d_[p] = nn_d_[p - 1]; nn_i_[p] = nn_i_[p - 1]; --p; }
        nn_d_[p] = d2;
        nn_i_[p] = cand_[c];
      }
    }
    if (found == 0) { y_(a) = q_prev_(i); continue; }
    double ws = 0.0, wy = 0.0;
    for (int t = 0; t < found; ++t) {
      const double w = 1.0 / (std::sqrt(static_cast<double>(nn_d_[t])) + 1e-6);
      ws += w;
      wy += w * q_prev_(nn_i_[t]);
    }
    y_(a) = static_cast<float>(wy / ws);
    gap_before += std::abs(y_(a) - q_prev_(i));
  }

  // Step 0 on the refined samples alone; the later ones (trust term on) and the bound in one pass over
  // [refined samples | trust set].
  for (int a = 0; a < n_; ++a) {
    sub_.input().col(a) = X.col(top_[a]);
    st_.input().col(a) = X.col(top_[a]);
  }
  st_.input().rightCols(Tn) = T;
  const bool trust = beta_ > 0.0;
  for (int step = 0; step < steps_; ++step) {
    q.zero_grads();
    if (step == 0 || !trust) {   // the trust term's gradient is zero at theta_prev
      refinement_loss(q, sub_, y_, nullptr, nullptr, 0.0, true);
    } else {
      q.forward(st_);
      const auto out = st_.output().row(0);
      st_.output_grad().row(0).head(n_) = (out.head(n_) - y_) * (2.0f / n_);
      st_.output_grad().row(0).tail(Tn) = (out.tail(Tn) - q_prev_t_) * static_cast<float>(2.0 * beta_ / Tn);
      q.backward(st_, false);
    }
    opt.step(q.params(), q.grads());
  }

  // The bound; with the critic scale it is relative to the spread of Q_prev over the trust set (a floor
  // keeps a constant critic from getting a zero region).
  double rho = rho_;
  if (rho_relative_) {
    const double m = static_cast<double>(q_prev_t_.mean());
    const double var = static_cast<double>((q_prev_t_.array() - static_cast<float>(m)).square().mean());
    rho = rho_ * std::max(var, 1e-6);
  }
  rho_used_ = rho;
  double dev = mean_deviation(q);
  int halvings = 0;
  while (dev > rho && halvings < backtracks_) {
    q.params() = theta_prev_ + 0.5f * (q.params() - theta_prev_);
    dev = mean_deviation(q);
    ++halvings;
  }
  double gap_after = 0.0;
  if (dev > rho) {   // no admissible step: keep the previous critic
    q.params() = theta_prev_;
    dev = 0.0;
    stats.refined = 0;
    for (int a = 0; a < n_; ++a) gap_after += std::abs(q_prev_(top_[a]) - y_(a));
  } else {
    stats.refined = n_;   // the last pass above ran on the kept parameters
    gap_after = static_cast<double>((st_.output().row(0).head(n_) - y_).cwiseAbs().sum());
  }
  stats.refine_halvings = halvings;
  stats.refine_deviation = dev;
  stats.refine_gap_before = gap_before / n_;
  stats.refine_gap_after = gap_after / n_;
}

}  // namespace usc
