// The cost-map metrics on small analytic maps whose values are derived by hand in the comments.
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
  EXPECT_NEAR(m.grad_mse, 5.0 / 64.0, kTol);
  // Contrast: U = the 4 truth cells, S = the other 60. Con(P) = 2/4 - 2/60 = 0.5 - 1/30;
  // Con(T) = 1, so the error is 0.5 + 1/30.
  EXPECT_NEAR(m.contrast_pred, 0.5 - 1.0 / 30.0, kTol);
  EXPECT_NEAR(m.contrast_error, 0.5 + 1.0 / 30.0, kTol);
  // Entropy: both maps spread their mass evenly over 4 cells: H = log 4 / log 64 = 1/3 each.
  EXPECT_NEAR(m.entropy_pred, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.entropy_true, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.entropy_error, 0.0, 1e-12);
  // MSE: 4 cells differ by 1 -> 4/64.
  EXPECT_DOUBLE_EQ(m.mse, 4.0 / 64.0);
}

TEST(MapMetrics, FlatPredictionAgainstDisc) {
  const Grid t = block(2, 2);
  const Grid p(8, 8, t.box, 0.3);
  const MapMetrics m = compare_maps(p, t);
  // N(flat) = 0, so GradMSE = mean |grad N(T)|^2: rows 2-3 each have derivative
  // [0,.5,.5,-.5,-.5,0,0,0] -> 1 per row; columns 2-3 the same -> 4 over 64 cells.
  EXPECT_NEAR(m.grad_mse, 4.0 / 64.0, kTol);
  // Con(flat) = 0 and Con(T) = 1.
  EXPECT_NEAR(m.contrast_error, 1.0, kTol);
  // H(flat) = 1 (tie rule), H(T) = log 4 / log 64 = 1/3.
  EXPECT_NEAR(m.entropy_error, 2.0 / 3.0, 1e-12);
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
  EXPECT_NEAR(gradient_mse(p, t), 1.75, 1e-6);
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
  EXPECT_GT(m.contrast_error, 0.1);
}

TEST(MapMetrics, ShapeMismatchIsAnError) {
  EXPECT_THROW(compare_maps(Grid(2, 2, Extents{}), Grid(2, 3, Extents{})), UscError);
}

}  // namespace
}  // namespace usc
