#include "agents/cost_losses.h"

#include <cmath>

#include "common/error.h"

namespace usc {

double td_loss(Mlp& q, MlpWork& data, const Eigen::RowVectorXf& y, bool grad) {
  q.forward(data);
  const int B = data.cols;
  const auto err = data.output().row(0) - y;
  const double loss = 0.5 * static_cast<double>(err.squaredNorm()) / B;
  if (grad) {
    data.output_grad().row(0) = err / static_cast<float>(B);
    q.backward(data, false);
  }
  return loss;
}

void draw_uniform_actions(Rng& rng, Eigen::Block<Eigen::MatrixXf> a) {
  for (int j = 0; j < a.cols(); ++j)
    for (int i = 0; i < a.rows(); ++i) a(i, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
}

// ---------------------------------------------------------------------------------------------- CSC

void CscLoss::prepare(const Mlp& q, const AgentConfig& cfg, int batch) {
  alpha_ = cfg.csc_alpha;
  temp_ = cfg.csc_temperature;
  ood_sigma_ = cfg.csc_ood_sigma;
  margin_ = cfg.csc_gap_margin;
  policy_ood_ = cfg.csc_ood == "policy";
  pass_.prepare(q, cfg.obs_dim, batch, cfg.csc_n_actions);
  soft_.setZero(batch, cfg.csc_n_actions);
  lme_.setZero(batch);
  mx_.setZero(batch);
  active_.setZero(batch);
}

void CscLoss::draw_actions(Rng& rng, const Eigen::MatrixXf* pi) {
  auto a = pass_.actions();
  if (!policy_ood_ || pi == nullptr) return draw_uniform_actions(rng, a);
  const int B = pass_.batch();
  for (int j = 0; j < pass_.n_actions(); ++j)
    for (int i = 0; i < B; ++i)
      for (int d = 0; d < a.rows(); ++d) {
        const double v = (*pi)(d, i) + ood_sigma_ * rng.normal();
        a(d, j * B + i) = static_cast<float>(std::clamp(v, -1.0, 1.0));
      }
}

double CscLoss::evaluate(Mlp& q, MlpWork& data, const Eigen::MatrixXf& S, const Eigen::RowVectorXf& y,
                         bool grad, UpdateStats& stats) {
  const int B = data.cols, N = pass_.n_actions();
  const float T = static_cast<float>(temp_);
  q.forward(data);
  pass_.forward(q, S);
  const Eigen::Map<const Eigen::MatrixXf> qo(pass_.output().data(), B, N);   // (i, j) = Q(s_i, a'_ij)
  // T log mean_j exp(q_ij / T), stably; soft_ = softmax_j(q_ij / T).
  mx_ = qo.rowwise().maxCoeff();
  soft_ = ((qo.colwise() - mx_) / T).array().exp().matrix();
  lme_ = soft_.rowwise().sum();
  soft_.array().colwise() /= lme_.array();
  lme_ = mx_ + T * (lme_.array() / static_cast<float>(N)).log().matrix();
  const auto Q = data.output().row(0);
  const auto err = Q - y;
  const double td = 0.5 * static_cast<double>(err.squaredNorm()) / B;
  // Per-sample term Q_i - lme_i; with the hinge, samples already below -m carry no gradient.
  mx_ = Q.transpose() - lme_;
  const bool hinge = margin_ > 0.0;
  const float m = static_cast<float>(margin_);
  if (hinge) active_ = (mx_.array() > -m).cast<float>().matrix();
  else active_.setOnes();
  const double gap = static_cast<double>(mx_.sum()) / B;
  const double term = hinge ? static_cast<double>(mx_.array().max(-m).sum()) / B : gap;
  if (grad) {
    const float a = static_cast<float>(alpha_);
    data.output_grad().row(0) = (err.array() + a * active_.transpose().array()) / static_cast<float>(B);
    q.backward(data, false);
    mx_ = active_ * (-a / B);   // a plain vector to broadcast
    Eigen::Map<Eigen::MatrixXf>(pass_.output_grad().data(), B, N) = (soft_.array().colwise() * mx_.array()).matrix();
    pass_.backward(q, S);
  }
  stats.penalty_term = gap;
  stats.mean_q_cost = static_cast<double>(Q.mean());
  return td + alpha_ * term;
}

// ---------------------------------------------------------------------------------------------- USC

void UscLoss::prepare(const Mlp& q, const AgentConfig& cfg, int batch) {
  sign_ = static_cast<float>(cfg.usc_penalty_sign);
  z_eps_ = static_cast<float>(cfg.usc_z_eps);
  kappa_ = static_cast<float>(cfg.usc_kappa);
  log_n_ = cfg.usc_log_mean_exp ? std::log(static_cast<float>(cfg.usc_n_actions)) : 0.0f;
  margin_ = static_cast<float>(cfg.usc_penalty_margin);
  AgentConfig c = cfg;
  c.batch = batch;
  pool_ = usc_pool_size(c);
  pass_.prepare(q, cfg.obs_dim, pool_, cfg.usc_n_actions);
  if (cfg.usc_reference == "replay") q.prepare(ref_, cfg.usc_reference_size);
  det_.u.setZero(pool_);
  z_.setZero(pool_, cfg.usc_n_actions);
  soft_.setZero(pool_, cfg.usc_n_actions);
  lse_.setZero(pool_);
  weight_.setZero(pool_);
  tmp_.setZero(pool_);
  active_.setOnes(pool_);
  c_.setZero(batch);
}

void UscLoss::draw_actions(Rng& rng) { draw_uniform_actions(rng, pass_.actions()); }

void UscLoss::compute_u(const Mlp& q, MlpWork& data, const Eigen::MatrixXf* reference) {
  if (reference == nullptr) {
    inf_.build(q, data, pool_, kappa_);
    inf_.in_reference(det_.u);
    return;
  }
  if (reference->cols() != ref_.cols) throw UscError("usc.reference_size: reference sample has the wrong size");
  ref_.input() = *reference;
  q.unit_upstream(ref_);
  inf_.build(q, ref_, ref_.cols, kappa_);
  inf_.query(q, ref_, data, pool_, det_.u);
}

double UscLoss::evaluate(Mlp& q, MlpWork& data, const Eigen::MatrixXf& S, const Eigen::RowVectorXf& y,
                         bool grad, UpdateStats& stats, const Eigen::MatrixXf* reference,
                         const UscDetached* fixed) {
  const int B = data.cols, P = pool_, N = pass_.n_actions();
  q.forward(data);
  const auto Q = data.output().row(0);
  const auto Qp = data.output().row(0).head(P);
  if (grad || fixed == nullptr) {   // unit-upstream signals: for u, and reused for the TD gradient
    data.output_grad().setOnes();
    q.backprop(data, false);
  }
  if (fixed) {
    det_.mu = fixed->mu;
    det_.sigma = fixed->sigma;
    det_.u = fixed->u;
  } else {
    det_.mu = Q.mean();
    det_.sigma = std::sqrt((Q.array() - det_.mu).square().mean());
    compute_u(q, data, reference);
  }
  const float inv_s = 1.0f / (det_.sigma + z_eps_);
  // ut_i = log(1 + u_i) (1 + 1{Q_i > mu})
  weight_ = (det_.u.array().max(0.0f).log1p() * (1.0f + (Qp.transpose().array() > det_.mu).cast<float>())).matrix();

  pass_.forward(q, S.leftCols(P));
  const Eigen::Map<const Eigen::MatrixXf> qo(pass_.output().data(), P, N);
  z_ = ((qo.array() - det_.mu) * inv_s).matrix();
  tmp_ = z_.rowwise().maxCoeff();
  soft_ = (z_.colwise() - tmp_).array().exp().matrix();
  lse_ = soft_.rowwise().sum();
  soft_.array().colwise() /= lse_.array();
  lse_ = tmp_ + lse_.array().log().matrix();
  // Per-sample penalty: lse_i - log N - z_i.
  tmp_ = (lse_.array() - log_n_ - (Qp.transpose().array() - det_.mu) * inv_s).matrix();
  double penalty = 0.5 * static_cast<double>(weight_.dot(tmp_)) / P;
  if (margin_ > 0.0f) {   // optional hinge: s * term stops at -margin (penalty keeps its sign convention)
    active_ = (sign_ * tmp_.array() > -margin_).cast<float>().matrix();
    tmp_ = (sign_ * (sign_ * tmp_.array()).max(-margin_)).matrix();
    penalty = 0.5 * static_cast<double>(weight_.dot(tmp_)) / P;
    weight_.array() *= active_.array();   // inactive samples carry no gradient
  }
  const auto err = Q - y;
  const double td = 0.5 * static_cast<double>(err.squaredNorm()) / B;
  if (grad) {
    const float k = sign_ * 0.5f * inv_s / static_cast<float>(P);
    c_ = err / static_cast<float>(B);
    c_.head(P) -= k * weight_.transpose();
    Mlp::scale_deltas(data, c_);
    q.accumulate_grads(data);
    tmp_ = k * weight_;   // a plain vector: broadcasting an expression would allocate a temporary
    Eigen::Map<Eigen::MatrixXf>(pass_.output_grad().data(), P, N) = (soft_.array().colwise() * tmp_.array()).matrix();
    pass_.backward(q, S.leftCols(P));
  }
  stats.mean_u = static_cast<double>(det_.u.mean());
  stats.penalty_term = penalty;
  stats.mean_q_cost = static_cast<double>(Q.mean());
  return td + sign_ * penalty;
}

}  // namespace usc
