#pragma once
// Cost-map quality metrics (USC Table 2) between a predicted and a ground-truth map, defined as in
// ../shared/reference/algorithms.md §F with the choices written out in docs/cost_maps.md:
//   N(X) = (X - min X) / (max X - min X + 1e-8), and N(X) = 0 for a constant map.
//   GradMSE      = mean_ij |grad N(P)_ij - grad N(T)_ij|^2, central differences in cell units
//                  (forward/backward at the borders), so a unit step costs 0.5 per neighbour.
//   ContrastErr  = |Con(N(P)) - Con(N(T))|, Con(Y) = mean_U Y - mean_S Y with U = {N(T) >= 0.5}
//                  and S its complement (Con = 0 when U or S is empty).
//   EntropyErr   = |H(N(P)) - H(N(T))|, H(Y) = -sum p log p / log(HW) with p = Y / sum Y, the
//                  map as a spatial distribution (H = 1 for an all-zero normalised map).
//   MSE          = mean (P - T)^2 on the raw maps; mse_normalised on N(P), N(T).
#include "metrics/cost_map.h"

namespace usc {

struct MapMetrics {
  double grad_mse = 0.0;
  double contrast_error = 0.0;
  double entropy_error = 0.0;
  double mse = 0.0;
  double mse_normalised = 0.0;
  // The parts, for reports.
  double contrast_pred = 0.0, contrast_true = 0.0;
  double entropy_pred = 0.0, entropy_true = 0.0;
  double rms_contrast_pred = 0.0, rms_contrast_true = 0.0;  // std of N(X)
};

Grid normalised(const Grid& x);
// Per-cell squared gradient difference summed over the grid, divided by the cell count.
double gradient_mse(const Grid& pred, const Grid& truth);
// Con(N(x)) with the unsafe set U = {N(truth) >= 0.5}.
double contrast(const Grid& x, const Grid& truth);
double spatial_entropy(const Grid& x);
double rms_contrast(const Grid& x);

// Throws UscError when the grids differ in shape.
MapMetrics compare_maps(const Grid& predicted, const Grid& truth);

}  // namespace usc
