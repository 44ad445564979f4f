// The fused products of agents/gemm.h against a double-precision triple loop: every epilogue, row
// counts around the kernel's 16-row vectors and 64-row blocks (and below 16, where Eigen computes),
// column counts around its 6- and 8-column tiles, B plain and transposed, strided views.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <string>

#include "agents/nn/gemm.h"
#include "common/error.h"
#include "common/rng.h"

namespace usc {
namespace {

Eigen::MatrixXf random_matrix(Rng& rng, int r, int c) {
  Eigen::MatrixXf m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

struct Shape {
  int m, n, k;
};

void check_case(Epilogue e, const Shape& s, bool b_transposed, Rng& rng) {
  const int pad = 3;   // every matrix is a view into a taller one: strides differ from row counts
  const Eigen::MatrixXf Abig = random_matrix(rng, s.m + pad, s.k);
  const Eigen::MatrixXf Bbig = b_transposed ? random_matrix(rng, s.n + pad, s.k) : random_matrix(rng, s.k + pad, s.n);
  const Eigen::VectorXf bias = Eigen::VectorXf::Random(s.m);
  const Eigen::MatrixXf mask = random_matrix(rng, s.m + pad, s.n);
  Eigen::MatrixXf C = random_matrix(rng, s.m + pad, s.n);
  const Eigen::MatrixXf C0 = C;
  GemmExtras x;
  x.bias = bias.data();
  x.mask = mask.data();
  x.ld_mask = mask.rows();
  const long b_row = b_transposed ? Bbig.rows() : 1, b_col = b_transposed ? 1 : Bbig.rows();
  gemm(e, s.m, s.n, s.k, Abig.data(), Abig.rows(), Bbig.data(), b_row, b_col, C.data(), C.rows(), x);
  const std::string what = "m " + std::to_string(s.m) + " n " + std::to_string(s.n) + " k " + std::to_string(s.k) +
                           (b_transposed ? " B^T" : " B") + " epilogue " + std::to_string(static_cast<int>(e));
  for (int j = 0; j < s.n; ++j) {
    for (int i = 0; i < s.m; ++i) {
      double p = 0.0;
      for (int kk = 0; kk < s.k; ++kk)
        p += static_cast<double>(Abig(i, kk)) * (b_transposed ? Bbig(j, kk) : Bbig(kk, j));
      double want = p;
      switch (e) {
        case Epilogue::Store: break;
        case Epilogue::Add: want = C0(i, j) + p; break;
        case Epilogue::Bias: want = p + bias(i); break;
        case Epilogue::BiasRelu: want = std::max(0.0, p + bias(i)); break;
        case Epilogue::MaskPositive: want = mask(i, j) > 0.0f ? p : 0.0; break;
      }
      ASSERT_NEAR(C(i, j), want, 1e-5 * (1.0 + s.k)) << what << " at (" << i << ", " << j << ")";
    }
    for (int i = s.m; i < s.m + pad; ++i) ASSERT_EQ(C(i, j), C0(i, j)) << what << ": wrote below the view";
  }
}

TEST(Gemm, EveryEpilogueAndShapeMatchesATripleLoop) {
  Rng rng(11);
  const Shape shapes[] = {{1, 256, 64},  {2, 9, 74},   {15, 7, 3},   {16, 1, 1},   {17, 6, 64},  {33, 13, 2},
                          {48, 8, 16},   {63, 5, 74},  {64, 256, 74}, {65, 12, 64}, {74, 14, 64}, {130, 19, 33},
                          {256, 7, 256}};
  for (const auto& s : shapes)
    for (Epilogue e : {Epilogue::Store, Epilogue::Add, Epilogue::Bias, Epilogue::BiasRelu, Epilogue::MaskPositive})
      for (bool t : {false, true}) check_case(e, s, t, rng);
}

TEST(Gemm, EmptySizesWriteNothingAndBadCallsAreErrors) {
  float c = 7.0f, a = 1.0f, b = 1.0f;
  gemm(Epilogue::Store, 0, 1, 1, &a, 1, &b, 1, 1, &c, 1);
  gemm(Epilogue::Store, 1, 0, 1, &a, 1, &b, 1, 1, &c, 1);
  EXPECT_EQ(c, 7.0f);
  gemm(Epilogue::Add, 1, 1, 0, &a, 1, &b, 1, 1, &c, 1);   // an empty sum adds nothing
  EXPECT_EQ(c, 7.0f);
  const float big[16] = {};
  float out[16] = {};
  EXPECT_THROW(gemm(Epilogue::Store, 2, 2, 2, big, 2, big, 2, 2, out, 2), UscError);
  EXPECT_THROW(gemm(Epilogue::Bias, 2, 2, 2, big, 2, big, 1, 2, out, 2), UscError);
  EXPECT_THROW(gemm(Epilogue::MaskPositive, 2, 2, 2, big, 2, big, 1, 2, out, 2), UscError);
  EXPECT_THROW(gemm(Epilogue::Store, -1, 2, 2, big, 2, big, 1, 2, out, 2), UscError);
}

TEST(Gemm, TransposeIntoMatchesEigenAcrossTiles) {
  Rng rng(12);
  for (int r : {1, 31, 32, 33, 70})
    for (int c : {1, 5, 64, 65}) {
      const Eigen::MatrixXf in = random_matrix(rng, r, c);
      Eigen::MatrixXf out = Eigen::MatrixXf::Zero(c, r);
      transpose_into(r, c, in.data(), r, out.data(), c);
      EXPECT_EQ(out, in.transpose()) << r << " x " << c;
    }
}

}  // namespace
}  // namespace usc
