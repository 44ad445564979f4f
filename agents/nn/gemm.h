#pragma once
// The MLP's matrix products with their element-wise follow-ups fused in: C = epilogue(A · B).
// On AVX-512 a register-blocked kernel reads A and B in place (no packing, no zero fill, no extra
// passes for bias, ReLU or the ReLU mask); it runs the update's products at 1.5-2x Eigen's GEMM
// (docs/benchmarks.md). Elsewhere, and for products with fewer than 16 rows, Eigen computes them.
// All matrices are column-major floats. Nothing here allocates.

namespace usc {

enum class Epilogue {
  Store,          // C = A·B
  Add,            // C += A·B
  Bias,           // C = A·B + bias (per row)
  BiasRelu,       // C = max(A·B + bias, 0)
  MaskPositive,   // C = A·B where mask > 0, else 0 (backprop through a ReLU: mask = its output)
};

struct GemmExtras {
  const float* bias = nullptr;   // m values (Bias, BiasRelu)
  const float* mask = nullptr;   // m x n, column stride ld_mask (MaskPositive)
  long ld_mask = 0;
};

// C (m x n, column stride ldc) = epilogue(A · B); A is m x k with column stride lda;
// B(kk, j) = b[kk * b_row + j * b_col], so B may be a matrix (b_row = 1) or a transposed one
// (b_col = 1). Exactly one of b_row, b_col must be 1 (unless k or n is 1).
void gemm(Epilogue e, int m, int n, int k, const float* a, long lda, const float* b, long b_row, long b_col,
          float* c, long ldc, const GemmExtras& extras = {});

// out (cols x rows, column stride ld_out) = in (rows x cols, column stride ld_in) transposed, by tiles
// (Eigen's whole-matrix transpose runs into cache-set conflicts at 256 x 256).
void transpose_into(int rows, int cols, const float* in, long ld_in, float* out, long ld_out);

// True when the AVX-512 kernel is compiled in (benchmarks report it).
bool gemm_uses_avx512();

}  // namespace usc
