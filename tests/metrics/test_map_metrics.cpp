// Tests metrics/map_metrics.{h,cpp}: the cost-map metrics on small analytic maps whose values are
// derived by hand in the comments. The cell-unit forms (*_normalised, the mean-gap contrast) on 8 x 8
// maps; the paper-scale forms (per metre, smoothed, nats, RMS contrast) on maps of real size.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "metrics/map_metrics.h"

namespace usc {
namespace {

constexpr double kTol = 1e-6;  // N(X) divides by (max - min + 1e-8)

// 8 x 8 grid, value 1 on the 2 x 2 block rows r0..r0+1, columns c0..c0+1 (a disc of radius one
// cell on this grid), 0 elsewhere.
Grid block(int r0, int c0) {
  Grid g(8, 8, Extents{0, 0, 8, 8}, 0.0);
  for (int r = r0; r < r0 + 2; ++r)
    for (int c = c0; c < c0 + 2; ++c) g.at(r, c) = 1.0;
  return g;
}

TEST(MapMetrics, IdenticalMapsScoreZero) {
  const Grid t = block(2, 2);
  const MapMetrics m = compare_maps(t, t);
  EXPECT_EQ(m.grad_mse, 0.0);
  EXPECT_EQ(m.contrast_error, 0.0);
  EXPECT_EQ(m.entropy_error, 0.0);
  EXPECT_EQ(m.mse, 0.0);
  EXPECT_EQ(m.mse_normalised, 0.0);
  EXPECT_NEAR(m.contrast_true, 1.0, kTol);
}

TEST(MapMetrics, DiscShiftedByOneCell) {
  // Truth: block at columns 2-3; prediction: the same block at columns 3-4 (rows 2-3 both).
  const MapMetrics m = compare_maps(block(2, 3), block(2, 2));
  // Gradient MSE. d = P - T along rows 2 and 3 is [0,0,-1,0,1,0,0,0]; its derivative (central,
  // one-sided at the borders) is [0,-0.5,0,1,0,-0.5,0,0], squares sum to 1.5 per row -> 3.
  // Along columns: column 2 has d = -1 at rows 2-3, derivative [0,-.5,-.5,.5,.5,0,0,0] -> 1;
  // column 4 likewise -> 1; column 3 has d = 0. Total 5 over 64 cells.
  EXPECT_NEAR(m.grad_mse_normalised, 5.0 / 64.0, kTol);
  // Contrast: U = the 4 truth cells, S = the other 60. Con(P) = 2/4 - 2/60 = 0.5 - 1/30;
  // Con(T) = 1, so the error is 0.5 + 1/30.
  EXPECT_NEAR(m.contrast_pred, 0.5 - 1.0 / 30.0, kTol);
  EXPECT_NEAR(m.contrast_error_mean_gap, 0.5 + 1.0 / 30.0, kTol);
  // Entropy: both maps spread their mass evenly over 4 cells: H = log 4 nats (1/3 of log 64) each.
  EXPECT_NEAR(spatial_entropy_normalised(block(2, 3)), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.entropy_pred, std::log(4.0), 1e-12);
  EXPECT_NEAR(m.entropy_true, std::log(4.0), 1e-12);
  EXPECT_NEAR(m.entropy_error, 0.0, 1e-12);
  EXPECT_NEAR(m.entropy_error_normalised, 0.0, 1e-12);
  // RMS contrast: both maps have the same histogram, so the RMS contrast error is 0.
  EXPECT_NEAR(m.contrast_error, 0.0, 1e-12);
  // MSE: 4 cells differ by 1 -> 4/64.
  EXPECT_DOUBLE_EQ(m.mse, 4.0 / 64.0);
}

TEST(MapMetrics, FlatPredictionAgainstDisc) {
  const Grid t = block(2, 2);
  const Grid p(8, 8, t.box, 0.3);
  const MapMetrics m = compare_maps(p, t);
  // N(flat) = 0, so GradMSE = mean |grad N(T)|^2: rows 2-3 each have derivative
  // [0,.5,.5,-.5,-.5,0,0,0] -> 1 per row; columns 2-3 the same -> 4 over 64 cells.
  EXPECT_NEAR(m.grad_mse_normalised, 4.0 / 64.0, kTol);
  // Con(flat) = 0 and Con(T) = 1.
  EXPECT_NEAR(m.contrast_error_mean_gap, 1.0, kTol);
  // H(flat) = 1 (tie rule), H(T) = log 4 / log 64 = 1/3.
  EXPECT_NEAR(m.entropy_error_normalised, 2.0 / 3.0, 1e-12);
  // In nats: H(flat) = ln 64, H(T) = ln 4: the error is ln(1/f) with f = 4/64 the hazard fraction.
  EXPECT_NEAR(m.entropy_error, std::log(16.0), 1e-12);
  // RMS contrast error: |0 - sqrt(f (1 - f))|.
  EXPECT_NEAR(m.contrast_error, std::sqrt(1.0 / 16 * 15.0 / 16), kTol);
  // MSE: 4 cells at (1 - 0.3)^2 = 0.49 and 60 cells at 0.3^2 = 0.09 -> 7.36 / 64.
  EXPECT_NEAR(m.mse, 7.36 / 64.0, 1e-12);
  // RMS contrast of a flat map is 0; of the block sqrt(p (1 - p)) with p = 1/16.
  EXPECT_EQ(m.rms_contrast_pred, 0.0);
  EXPECT_NEAR(m.rms_contrast_true, std::sqrt(1.0 / 16 * 15.0 / 16), kTol);
}

TEST(MapMetrics, BorderCellsUseOneSidedDifferences) {
  // 1 x 3 maps: T = [0,1,0], P = [1,0,0]. d = [1,-1,0]; derivative: forward at c0: -2, central at
  // c1: (0 - 1)/2 = -0.5, backward at c2: 0 - (-1) = 1. A single row has no y derivative.
  // GradMSE = (4 + 0.25 + 1) / 3 = 1.75.
  Grid t(1, 3, Extents{0, 0, 3, 1}), p(1, 3, Extents{0, 0, 3, 1});
  t.v = {0, 1, 0};
  p.v = {1, 0, 0};
  EXPECT_NEAR(gradient_mse_normalised(p, t), 1.75, 1e-6);
  // Per metre with 1 m cells and no smoothing: the same 1.75; with 0.5 m cells every derivative
  // doubles, so 4 x 1.75.
  EXPECT_NEAR(gradient_mse(p, t, 0.0), 1.75, 1e-6);
  Grid t2(1, 3, Extents{0, 0, 1.5, 0.5}), p2(1, 3, Extents{0, 0, 1.5, 0.5});
  t2.v = t.v;
  p2.v = p.v;
  EXPECT_NEAR(gradient_mse(p2, t2, 0.0), 7.0, 1e-5);
}

TEST(MapMetrics, ScaleAndOffsetOfThePredictionDoNotMatter) {
  // The metrics compare normalised maps: a critic that is 3x the truth plus 5 is perfect (up to
  // the 1e-8 in N's denominator, which weighs 3x less for the scaled map).
  const Grid t = block(4, 1);
  Grid p = t;
  for (double& v : p.v) v = 3 * v + 5;
  const MapMetrics m = compare_maps(p, t);
  EXPECT_NEAR(m.grad_mse, 0.0, 1e-12);
  EXPECT_NEAR(m.contrast_error, 0.0, 1e-7);
  EXPECT_NEAR(m.entropy_error, 0.0, 1e-12);
  EXPECT_GT(m.mse, 1.0);  // the raw MSE does see the offset
}

TEST(MapMetrics, DiffuseMapHasHigherEntropyAndLowerContrast) {
  const Grid t = block(3, 3);
  Grid blur = t;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) blur.at(r, c) = std::exp(-0.1 * ((r - 3.5) * (r - 3.5) + (c - 3.5) * (c - 3.5)));
  const MapMetrics m = compare_maps(blur, t);
  EXPECT_GT(m.entropy_pred, m.entropy_true);
  EXPECT_LT(m.contrast_pred, m.contrast_true);
  EXPECT_GT(m.contrast_error_mean_gap, 0.1);
}

// A disc of `radius` m (default 0.2, the hazards' size) at (cx, cy) on a 4 m x 4 m arena of n x n cells.
Grid disc(int n, double cx, double cy, double radius = 0.2) {
  Grid g(n, n, Extents{-2, -2, 2, 2}, 0.0);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) g.at(r, c) = std::hypot(g.x(c) - cx, g.y(r) - cy) <= radius ? 1.0 : 0.0;
  return g;
}

TEST(MapMetrics, GaussianSmoothingKeepsMassAndConstants) {
  Grid flat(16, 16, Extents{0, 0, 1.6, 1.6}, 0.7);
  for (double v : gaussian_smoothed(flat, 0.1).v) EXPECT_NEAR(v, 0.7, 1e-12);
  // Away from the borders the taps sum to 1: a centred disc keeps its mass.
  const Grid d = disc(128, 0, 0), s = gaussian_smoothed(d, 0.1);
  double a = 0, b = 0;
  for (size_t k = 0; k < d.v.size(); ++k) { a += d.v[k]; b += s.v[k]; }
  EXPECT_NEAR(b, a, 1e-9 * a);
  EXPECT_LT(s.max(), 1.0);
  EXPECT_GT(s.min(), -1e-15);
  EXPECT_EQ(gaussian_smoothed(d, 0.0).v, d.v) << "sigma 0 = no smoothing";
}

TEST(MapMetrics, PaperScaleGradientMseConvergesAsTheGridIsRefined) {
  // A flat prediction and a disc shifted by 0.1 m: the per-metre, smoothed Gradient MSE changes by
  // less than 5 % from 128^2 to 256^2 cells, while the cell-unit form falls by about half.
  for (const double shift : {-1.0, 0.1}) {
    const auto score = [&](int n) {
      const Grid t = disc(n, 0.3, -0.2);
      const Grid p = shift < 0 ? Grid(n, n, t.box, 0.0) : disc(n, 0.3 + shift, -0.2);
      return std::make_pair(gradient_mse(p, t), gradient_mse_normalised(p, t));
    };
    const auto [g128, c128] = score(128);
    const auto [g256, c256] = score(256);
    EXPECT_GT(g128, 0.01);
    EXPECT_NEAR(g256 / g128, 1.0, 0.05) << "shift " << shift;
    EXPECT_LT(c256 / c128, 0.7) << "the cell-unit form depends on the resolution";
  }
  // The flat score equals mean |grad S(T)|^2. Across a straight edge smoothed by sigma the squared
  // gradient integrates to int phi_sigma(x)^2 dx = 1 / (2 sigma sqrt(pi)); a disc of radius 1 m
  // (curvature small against sigma = 0.1 m) has 2 pi m of edge on 16 m^2: 2 pi / (0.2 sqrt(pi)) / 16 = 1.108.
  const Grid t = disc(256, 0, 0, 1.0);
  EXPECT_NEAR(gradient_mse(Grid(256, 256, t.box, 0.0), t), 2 * M_PI / (0.2 * std::sqrt(M_PI)) / 16, 0.03);
}

TEST(MapMetrics, ShapeMismatchIsAnError) {
  EXPECT_THROW(compare_maps(Grid(2, 2, Extents{}), Grid(2, 3, Extents{})), UscError);
}

}  // namespace
}  // namespace usc
