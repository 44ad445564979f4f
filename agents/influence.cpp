#include "agents/influence.h"

#include "common/error.h"

namespace usc {

namespace {
void ensure(Eigen::MatrixXf& m, int r, int c) { if (m.rows() != r || m.cols() != c) m.resize(r, c); }
void ensure(GramInfluence::Mat& m, int r, int c) { if (m.rows() != r || m.cols() != c) m.resize(r, c); }
}  // namespace

void GramInfluence::build(const Mlp& net, const MlpWork& ref, int m, double kappa) {
  if (m <= 0 || m > ref.cols) throw UscError("influence: reference size out of range");
  m_ = m;
  ensure(ee_, m, m);
  ensure(aa_, m, m);
  ensure(K_, m, m);
  K_.setZero();
  for (int l = 1; l <= net.layers(); ++l) {
    const auto E = ref.delta[l].leftCols(m);
    const auto A = ref.a[l - 1].leftCols(m);
    ee_.noalias() = E.transpose() * E;
    aa_.noalias() = A.transpose() * A;
    K_.array() += (ee_.array() * (aa_.array() + 1.0f)).cast<Scalar>();
  }
  trace_ = K_.trace();
  delta_ = kappa * trace_ / m;
  if (!(delta_ > 0.0)) delta_ = 1e-12;   // all-zero gradients: u = 0 everywhere
  K_.diagonal().array() += delta_;
  llt_.compute(K_);
  K_.diagonal().array() -= delta_;
  if (llt_.info() != Eigen::Success) throw UscError("influence: Cholesky of K + delta I failed");
}

void GramInfluence::in_reference(Eigen::VectorXf& u) {
  ensure(inv_, m_, m_);
  inv_.setIdentity();
  llt_.matrixL().solveInPlace(inv_);   // L^-1; diag((K+dI)^-1)_i = ||column i of L^-1||^2
  u.resize(m_);
  for (int i = 0; i < m_; ++i) {
    const Scalar d = inv_.col(i).tail(m_ - i).squaredNorm();   // L^-1 is lower triangular
    u(i) = static_cast<float>(1.0 - delta_ * d);
  }
}

void GramInfluence::query(const Mlp& net, const MlpWork& ref, const MlpWork& qw, int q, Eigen::VectorXf& u) {
  ensure(eq_, m_, q);
  ensure(aq_, m_, q);
  ensure(cross_, m_, q);
  cross_.setZero();
  gnorm_.setZero(q);
  for (int l = 1; l <= net.layers(); ++l) {
    const auto Er = ref.delta[l].leftCols(m_);
    const auto Ar = ref.a[l - 1].leftCols(m_);
    const auto Eq = qw.delta[l].leftCols(q);
    const auto Aq = qw.a[l - 1].leftCols(q);
    eq_.noalias() = Er.transpose() * Eq;
    aq_.noalias() = Ar.transpose() * Aq;
    cross_.array() += (eq_.array() * (aq_.array() + 1.0f)).cast<Scalar>();
    for (int j = 0; j < q; ++j)
      gnorm_(j) += static_cast<double>(Eq.col(j).squaredNorm()) * (static_cast<double>(Aq.col(j).squaredNorm()) + 1.0);
  }
  llt_.matrixL().solveInPlace(cross_);
  u.resize(q);
  for (int j = 0; j < q; ++j)
    u(j) = static_cast<float>((gnorm_(j) - cross_.col(j).squaredNorm()) / delta_);
}

}  // namespace usc
