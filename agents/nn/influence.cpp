#include "agents/nn/influence.h"

#include <algorithm>

#include "agents/nn/gemm.h"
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

// C (m x n) = X^T Y for column-major X (k x m, the transposed copy xt is m x k) and Y (k x n, leading
// dimension ldy), on the GEMM kernel.
void product_tn(const Eigen::MatrixXf& xt, const float* y, long ldy, int n, Eigen::MatrixXf& c) {
  const int m = static_cast<int>(xt.rows()), k = static_cast<int>(xt.cols());
  ensure(c, m, n);
  gemm(Epilogue::Store, m, n, k, xt.data(), m, y, 1, ldy, c.data(), m);
}
}  // namespace

void GramInfluence::build(const Mlp& net, const MlpWork& ref, int m, double kappa) {
  if (m <= 0 || m > ref.cols) throw UscError("influence: reference size out of range");
  m_ = m;
  have_inv_ = false;
  const int L = net.layers();
  if (static_cast<int>(et_.size()) != L + 1) {
    et_.assign(L + 1, Eigen::MatrixXf());
    at_.assign(L + 1, Eigen::MatrixXf());
  }
  ensure(K_, m, m);
  K_.setZero();
  // Per layer: the transposed signals (kept for the query), then the two Gram factors as full products
  // (X^T X is bitwise symmetric: each entry sums the same products in the same order).
  for (int l = 1; l <= L; ++l) {
    const int nl = net.sizes()[l], np = net.sizes()[l - 1];
    ensure(et_[l], m, nl);
    ensure(at_[l], m, np);
    transpose_into(nl, m, ref.delta[l].data(), nl, et_[l].data(), m);
    transpose_into(np, m, ref.a[l - 1].data(), np, at_[l].data(), m);
    product_tn(et_[l], ref.delta[l].data(), nl, m, ee_);
    product_tn(at_[l], ref.a[l - 1].data(), np, m, aa_);
    K_.array() += ee_.array() * (aa_.array() + 1.0f);
  }
  trace_ = K_.trace();
  delta_ = kappa * trace_ / m;
  if (!(delta_ > 0.0)) delta_ = 1e-12;   // all-zero gradients: u = 0 everywhere
  K_.diagonal().array() += static_cast<Scalar>(delta_);
  llt_.compute(K_);
  K_.diagonal().array() -= static_cast<Scalar>(delta_);
  if (llt_.info() != Eigen::Success) throw UscError("influence: Cholesky of K + delta I failed");
}

void GramInfluence::invert_factor() {
  if (have_inv_) return;
  ensure(inv_, m_, m_);
  ensure(tmp_, m_, m_);
  lower_inverse(llt_.matrixLLT(), inv_, tmp_, 0, m_);   // L^-1, lower triangular (zeros above)
  have_inv_ = true;
}

void GramInfluence::in_reference(Eigen::VectorXf& u) {
  invert_factor();   // diag((K+dI)^-1)_i = ||column i of L^-1||^2
  u.resize(m_);
  for (int i = 0; i < m_; ++i) {
    const double d = inv_.col(i).tail(m_ - i).squaredNorm();   // L^-1 is lower triangular
    u(i) = static_cast<float>(std::max(0.0, 1.0 - delta_ * d));
  }
}

void GramInfluence::query(const Mlp& net, const MlpWork& ref, const MlpWork& qw, int q, Eigen::VectorXf& u) {
  if (ref.cols < m_ || static_cast<int>(et_.size()) != net.layers() + 1)
    throw UscError("influence: query against a workspace other than the last build's");
  ensure(cross_, m_, q);
  gnorm_.setZero(q);
  for (int l = 1; l <= net.layers(); ++l) {
    const int nl = net.sizes()[l], np = net.sizes()[l - 1];
    product_tn(et_[l], qw.delta[l].data(), nl, q, eq_);   // E_ref^T E_q
    product_tn(at_[l], qw.a[l - 1].data(), np, q, aq_);   // A_ref^T A_q
    if (l == 1) cross_.array() = eq_.array() * (aq_.array() + 1.0f);
    else cross_.array() += eq_.array() * (aq_.array() + 1.0f);
    en_ = qw.delta[l].leftCols(q).colwise().squaredNorm().transpose();
    an_ = qw.a[l - 1].leftCols(q).colwise().squaredNorm().transpose();
    gnorm_.array() += en_.cast<double>().array() * (an_.cast<double>().array() + 1.0);
  }
  // k^T (K + dI)^-1 k = ||L^-1 k||^2: one product with L^-1 instead of a triangular solve.
  invert_factor();
  ensure(eq_, m_, q);
  gemm(Epilogue::Store, m_, q, m_, inv_.data(), m_, cross_.data(), 1, m_, eq_.data(), m_);
  u.resize(q);
  for (int j = 0; j < q; ++j)
    u(j) = static_cast<float>(std::max(0.0, (gnorm_(j) - static_cast<double>(eq_.col(j).squaredNorm())) / delta_));
}

}  // namespace usc
