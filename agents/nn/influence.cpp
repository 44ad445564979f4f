#include "agents/nn/influence.h"

#include <algorithm>

#include "common/error.h"

namespace usc {

namespace {
void ensure(Eigen::MatrixXf& m, int r, int c) { if (m.rows() != r || m.cols() != c) m.resize(r, c); }

// X = L^-1 on the diagonal block [o, o + n) of the lower-triangular L, by halves:
// X11 = L11^-1, X22 = L22^-1, X21 = -X22 (L21 X11). M^3/3 flops, mostly in GEMMs (a triangular solve
// against the identity costs M^3 and runs far slower in Eigen).
template <class Mat>
void lower_inverse(const Mat& L, Mat& X, Mat& tmp, int o, int n) {
  if (n <= 32) {
    auto x = X.block(o, o, n, n);
    x.setIdentity();
    L.block(o, o, n, n).template triangularView<Eigen::Lower>().solveInPlace(x);
    return;
  }
  const int h = n / 2;
  lower_inverse(L, X, tmp, o, h);
  lower_inverse(L, X, tmp, o + h, n - h);
  auto T = tmp.block(0, 0, n - h, h);
  T.noalias() = L.block(o + h, o, n - h, h) * X.block(o, o, h, h).template triangularView<Eigen::Lower>();
  auto X21 = X.block(o + h, o, n - h, h);
  X21.setZero();   // "-=" rather than "= -(...)": negating the product would allocate a temporary
  X21.noalias() -= X.block(o + h, o + h, n - h, n - h).template triangularView<Eigen::Lower>() * T;
  X.block(o, o + h, h, n - h).setZero();
}
}  // namespace

void GramInfluence::build(const Mlp& net, const MlpWork& ref, int m, double kappa) {
  if (m <= 0 || m > ref.cols) throw UscError("influence: reference size out of range");
  m_ = m;
  ensure(ee_, m, m);
  ensure(aa_, m, m);
  ensure(K_, m, m);
  K_.setZero();
  // Symmetric rank-k updates (lower triangle only: half the flops of a GEMM).
  for (int l = 1; l <= net.layers(); ++l) {
    const auto E = ref.delta[l].leftCols(m);
    const auto A = ref.a[l - 1].leftCols(m);
    ee_.setZero();
    ee_.selfadjointView<Eigen::Lower>().rankUpdate(E.transpose());
    aa_.setZero();
    aa_.selfadjointView<Eigen::Lower>().rankUpdate(A.transpose());
    K_.array() += ee_.array() * (aa_.array() + 1.0f);
  }
  K_.triangularView<Eigen::StrictlyUpper>() = K_.transpose();
  trace_ = K_.trace();
  delta_ = kappa * trace_ / m;
  if (!(delta_ > 0.0)) delta_ = 1e-12;   // all-zero gradients: u = 0 everywhere
  K_.diagonal().array() += static_cast<Scalar>(delta_);
  llt_.compute(K_);
  K_.diagonal().array() -= static_cast<Scalar>(delta_);
  if (llt_.info() != Eigen::Success) throw UscError("influence: Cholesky of K + delta I failed");
}

void GramInfluence::in_reference(Eigen::VectorXf& u) {
  ensure(inv_, m_, m_);
  ensure(tmp_, m_, m_);
  lower_inverse(llt_.matrixLLT(), inv_, tmp_, 0, m_);   // L^-1; diag((K+dI)^-1)_i = ||column i of L^-1||^2
  u.resize(m_);
  for (int i = 0; i < m_; ++i) {
    const double d = inv_.col(i).tail(m_ - i).squaredNorm();   // L^-1 is lower triangular
    u(i) = static_cast<float>(std::max(0.0, 1.0 - delta_ * d));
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
    cross_.array() += eq_.array() * (aq_.array() + 1.0f);
    for (int j = 0; j < q; ++j)
      gnorm_(j) += static_cast<double>(Eq.col(j).squaredNorm()) * (static_cast<double>(Aq.col(j).squaredNorm()) + 1.0);
  }
  llt_.matrixL().solveInPlace(cross_);
  u.resize(q);
  for (int j = 0; j < q; ++j)
    u(j) = static_cast<float>(std::max(0.0, (gnorm_(j) - static_cast<double>(cross_.col(j).squaredNorm())) / delta_));
}

}  // namespace usc
