#include "agents/nn/gemm.h"

#include <Eigen/Core>

#include <algorithm>
#include <type_traits>

#include "common/error.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace usc {

namespace {

using Stride = Eigen::OuterStride<>;
using CMap = Eigen::Map<const Eigen::MatrixXf, 0, Stride>;
using Map = Eigen::Map<Eigen::MatrixXf, 0, Stride>;

template <class Product>
void apply_epilogue(Epilogue e, Map C, const Product& p, const GemmExtras& x) {
  const long m = C.rows(), n = C.cols();
  switch (e) {
    case Epilogue::Store: C.noalias() = p; break;
    case Epilogue::Add: C.noalias() += p; break;
    case Epilogue::Bias:
    case Epilogue::BiasRelu:
      C.noalias() = p;
      C.colwise() += Eigen::Map<const Eigen::VectorXf>(x.bias, m);
      if (e == Epilogue::BiasRelu) C = C.cwiseMax(0.0f);
      break;
    case Epilogue::MaskPositive: {
      C.noalias() = p;
      const CMap M(x.mask, m, n, Stride(x.ld_mask));
      C = (M.array() > 0.0f).select(C, 0.0f);
      break;
    }
  }
}

// The portable path: Eigen's GEMM on views of the same memory.
void gemm_eigen(Epilogue e, int m, int n, int k, const float* a, long lda, const float* b, long b_row, long b_col,
                float* c, long ldc, const GemmExtras& x) {
  const CMap A(a, m, k, Stride(lda));
  Map C(c, m, n, Stride(ldc));
  if (b_row == 1) {
    const CMap B(b, k, n, Stride(std::max<long>(b_col, k)));
    apply_epilogue(e, C, A * B, x);
  } else {
    const CMap Bt(b, n, k, Stride(std::max<long>(b_row, n)));
    apply_epilogue(e, C, A * Bt.transpose(), x);
  }
}

#if defined(__AVX512F__)

// One register tile: MV vectors of 16 rows by NC columns of C, accumulated over all of k with A's
// column segment loaded once per kk and each B value broadcast once. The last vector is masked.
template <int MV, int NC, Epilogue E>
inline void tile(int k, const float* A, long lda, const float* B, long bk, long bj, float* C, long ldc,
                 __mmask16 last, const GemmExtras& x, long row0, long col0) {
  __m512 acc[MV][NC];
#pragma GCC unroll 4
  for (int v = 0; v < MV; ++v)
#pragma GCC unroll 8
    for (int c = 0; c < NC; ++c) acc[v][c] = _mm512_setzero_ps();
  for (int kk = 0; kk < k; ++kk) {
    __m512 av[MV];
    const float* ap = A + kk * lda;
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v)
      av[v] = v == MV - 1 ? _mm512_maskz_loadu_ps(last, ap + 16 * v) : _mm512_loadu_ps(ap + 16 * v);
    const float* bp = B + kk * bk;
#pragma GCC unroll 8
    for (int c = 0; c < NC; ++c) {
      const __m512 bv = _mm512_set1_ps(bp[c * bj]);
#pragma GCC unroll 4
      for (int v = 0; v < MV; ++v) acc[v][c] = _mm512_fmadd_ps(av[v], bv, acc[v][c]);
    }
  }
#pragma GCC unroll 8
  for (int c = 0; c < NC; ++c) {
    float* cp = C + c * ldc;
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) {
      const __mmask16 mk = v == MV - 1 ? last : static_cast<__mmask16>(0xFFFF);
      __m512 r = acc[v][c];
      if constexpr (E == Epilogue::Add) r = _mm512_add_ps(r, _mm512_maskz_loadu_ps(mk, cp + 16 * v));
      if constexpr (E == Epilogue::Bias || E == Epilogue::BiasRelu)
        r = _mm512_add_ps(r, _mm512_maskz_loadu_ps(mk, x.bias + row0 + 16 * v));
      if constexpr (E == Epilogue::BiasRelu) r = _mm512_max_ps(r, _mm512_setzero_ps());
      if constexpr (E == Epilogue::MaskPositive) {
        const __m512 mv = _mm512_maskz_loadu_ps(mk, x.mask + (col0 + c) * x.ld_mask + row0 + 16 * v);
        r = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(mv, _mm512_setzero_ps(), _CMP_GT_OQ), r);
      }
      _mm512_mask_storeu_ps(cp + 16 * v, mk, r);
    }
  }
}

template <int MV, int NC, Epilogue E>
inline void one_tile(int k, const float* A, long lda, const float* B, long bk, long bj, float* C, long ldc,
                     __mmask16 last, const GemmExtras& x, long row0, long j) {
  tile<MV, NC, E>(k, A, lda, B + j * bj, bk, bj, C + j * ldc, ldc, last, x, row0, j);
}

// All columns for one block of up to 64 rows: full tiles of NR columns, then one narrower tile.
template <int MV, Epilogue E>
void row_block(int n, int k, const float* A, long lda, const float* B, long bk, long bj, float* C, long ldc,
               __mmask16 last, const GemmExtras& x, long row0) {
  constexpr int NR = MV >= 3 ? 6 : 8;   // accumulators + A vectors + one broadcast fit 32 registers
  long j = 0;
  for (; j + NR <= n; j += NR) one_tile<MV, NR, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j);
  switch (n - j) {
    case 1: one_tile<MV, 1, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    case 2: one_tile<MV, 2, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    case 3: one_tile<MV, 3, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    case 4: one_tile<MV, 4, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    case 5: one_tile<MV, 5, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    case 6: if constexpr (NR > 6) one_tile<MV, 6, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    case 7: if constexpr (NR > 7) one_tile<MV, 7, E>(k, A, lda, B, bk, bj, C, ldc, last, x, row0, j); break;
    default: break;
  }
}

template <Epilogue E>
void gemm_avx512(int m, int n, int k, const float* a, long lda, const float* b, long b_row, long b_col, float* c,
                 long ldc, const GemmExtras& x) {
  for (long i = 0; i < m; i += 64) {
    const int rows = static_cast<int>(std::min<long>(64, m - i));
    const int mv = (rows + 15) / 16;
    const int tail = rows - 16 * (mv - 1);
    const auto last = static_cast<__mmask16>((1u << tail) - 1u);
    switch (mv) {
      case 4: row_block<4, E>(n, k, a + i, lda, b, b_row, b_col, c + i, ldc, last, x, i); break;
      case 3: row_block<3, E>(n, k, a + i, lda, b, b_row, b_col, c + i, ldc, last, x, i); break;
      case 2: row_block<2, E>(n, k, a + i, lda, b, b_row, b_col, c + i, ldc, last, x, i); break;
      default: row_block<1, E>(n, k, a + i, lda, b, b_row, b_col, c + i, ldc, last, x, i); break;
    }
  }
}

#endif

}  // namespace

void gemm(Epilogue e, int m, int n, int k, const float* a, long lda, const float* b, long b_row, long b_col,
          float* c, long ldc, const GemmExtras& x) {
  if (m < 0 || n < 0 || k < 0) throw UscError("gemm: negative size");
  if (m == 0 || n == 0) return;
  if (b_row != 1 && b_col != 1 && k > 1 && n > 1) throw UscError("gemm: B needs a unit row or column stride");
  if ((e == Epilogue::Bias || e == Epilogue::BiasRelu) && x.bias == nullptr) throw UscError("gemm: bias missing");
  if (e == Epilogue::MaskPositive && x.mask == nullptr) throw UscError("gemm: mask missing");
#if defined(__AVX512F__)
  // Below 16 rows (the heads' 1- and 2-row products) the kernel would mostly compute masked lanes.
  if (m >= 16) {
    switch (e) {
      case Epilogue::Store: return gemm_avx512<Epilogue::Store>(m, n, k, a, lda, b, b_row, b_col, c, ldc, x);
      case Epilogue::Add: return gemm_avx512<Epilogue::Add>(m, n, k, a, lda, b, b_row, b_col, c, ldc, x);
      case Epilogue::Bias: return gemm_avx512<Epilogue::Bias>(m, n, k, a, lda, b, b_row, b_col, c, ldc, x);
      case Epilogue::BiasRelu: return gemm_avx512<Epilogue::BiasRelu>(m, n, k, a, lda, b, b_row, b_col, c, ldc, x);
      case Epilogue::MaskPositive:
        return gemm_avx512<Epilogue::MaskPositive>(m, n, k, a, lda, b, b_row, b_col, c, ldc, x);
    }
  }
#endif
  // Normalise the strides of a single row or column of B so Eigen sees one layout.
  if (k == 1 && b_row != 1) b_row = 1;
  else if (n == 1 && b_row != 1 && b_col != 1) b_col = 1;
  gemm_eigen(e, m, n, k, a, lda, b, b_row, b_col, c, ldc, x);
}

#if defined(__AVX512F__)
namespace {
// One tile of up to 16 x 16: out[j + i ld_out] = in[i + j ld_in] for i < nr, j < nc, in registers
// (4 rounds of shuffles); missing rows and columns are masked off.
inline void transpose_tile16(int nr, int nc, const float* in, long ld_in, float* out, long ld_out) {
  const auto mr = static_cast<__mmask16>((1u << nr) - 1u), mc = static_cast<__mmask16>((1u << nc) - 1u);
  __m512 r[16], t[16];
  for (int c = 0; c < 16; ++c) r[c] = c < nc ? _mm512_maskz_loadu_ps(mr, in + c * ld_in) : _mm512_setzero_ps();
  for (int c = 0; c < 16; c += 2) {
    t[c] = _mm512_unpacklo_ps(r[c], r[c + 1]);
    t[c + 1] = _mm512_unpackhi_ps(r[c], r[c + 1]);
  }
  for (int c = 0; c < 16; c += 4) {
    r[c] = _mm512_shuffle_ps(t[c], t[c + 2], _MM_SHUFFLE(1, 0, 1, 0));
    r[c + 1] = _mm512_shuffle_ps(t[c], t[c + 2], _MM_SHUFFLE(3, 2, 3, 2));
    r[c + 2] = _mm512_shuffle_ps(t[c + 1], t[c + 3], _MM_SHUFFLE(1, 0, 1, 0));
    r[c + 3] = _mm512_shuffle_ps(t[c + 1], t[c + 3], _MM_SHUFFLE(3, 2, 3, 2));
  }
  for (int h = 0; h < 16; h += 8)
    for (int c = 0; c < 4; ++c) {
      t[h + c] = _mm512_shuffle_f32x4(r[h + c], r[h + c + 4], 0x88);
      t[h + c + 4] = _mm512_shuffle_f32x4(r[h + c], r[h + c + 4], 0xdd);
    }
  for (int c = 0; c < 8; ++c) {
    r[c] = _mm512_shuffle_f32x4(t[c], t[c + 8], 0x88);
    r[c + 8] = _mm512_shuffle_f32x4(t[c], t[c + 8], 0xdd);
  }
  for (int i = 0; i < nr; ++i) _mm512_mask_storeu_ps(out + i * ld_out, mc, r[i]);
}
}  // namespace
#endif

void transpose_into(int rows, int cols, const float* in, long ld_in, float* out, long ld_out) {
#if defined(__AVX512F__)
  for (int j0 = 0; j0 < cols; j0 += 16)
    for (int i0 = 0; i0 < rows; i0 += 16)
      transpose_tile16(std::min(16, rows - i0), std::min(16, cols - j0), in + i0 + j0 * ld_in, ld_in,
                       out + j0 + i0 * ld_out, ld_out);
  return;
#endif
  constexpr int T = 32;
  for (int j0 = 0; j0 < cols; j0 += T)
    for (int i0 = 0; i0 < rows; i0 += T) {
      const int je = std::min(cols, j0 + T), ie = std::min(rows, i0 + T);
      for (int i = i0; i < ie; ++i)
        for (int j = j0; j < je; ++j) out[j + i * ld_out] = in[i + j * ld_in];
    }
}

bool gemm_uses_avx512() {
#if defined(__AVX512F__)
  return true;
#else
  return false;
#endif
}

}  // namespace usc
