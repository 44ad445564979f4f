#pragma once
// Cost-map quality metrics (USC Table 2) between a predicted and a ground-truth map, on the paper's
// scale (docs/cost_maps.md gives every choice; ../shared/reference/algorithms.md §F the origin):
//   N(X) = (X - min X) / (max X - min X + 1e-8), and N(X) = 0 for a constant map.
//   GradMSE     = mean_ij |grad N(S(P))_ij - grad N(S(T))_ij|^2 with gradients per metre (cell
//                 spacing dx, dy; central inside, one-sided at the edges, as numpy.gradient) and S a
//                 separable Gaussian of sigma metres (truncated at 4 sigma, normalised, borders
//                 replicated; sigma 0 = none). Smoothing makes the value converge as the grid is refined.
//   ContrastErr = |RMS(N(P)) - RMS(N(T))|, RMS(Y) = std of Y (unsmoothed).
//   EntropyErr  = |H(N(P)) - H(N(T))| in nats, H(Y) = -sum p ln p with p = Y / sum Y, the map as a
//                 spatial distribution; a flat map is uniform, H = ln(HW). So a flat prediction
//                 against an indicator truth covering a fraction f scores ln(1/f).
// The earlier, resolution-dependent forms stay as *_normalised variants: gradients in cell units
// without smoothing, entropy divided by ln(HW); and the mean-gap contrast
//   Con(Y) = mean_U Y - mean_S Y, U = {N(T) >= 0.5}, S its complement, error |Con(N(P)) - Con(N(T))|.
//   MSE = mean (P - T)^2 on the raw maps; mse_normalised on N(P), N(T).
#include "metrics/cost_map.h"

namespace usc {

inline constexpr double kDefaultMetricSigma = 0.1;  // metres: the hazards' radius scale

struct MetricOptions {
  double sigma = kDefaultMetricSigma;  // Gaussian smoothing of Gradient MSE, metres (0 = none)
};

struct MapMetrics {
  double grad_mse = 0.0;
  double contrast_error = 0.0;
  double entropy_error = 0.0;
  double grad_mse_normalised = 0.0;       // cell units, unsmoothed
  double entropy_error_normalised = 0.0;  // entropies divided by ln(HW)
  double contrast_error_mean_gap = 0.0;   // |Con(N(P)) - Con(N(T))|
  double mse = 0.0;
  double mse_normalised = 0.0;
  double sigma = 0.0;                     // the smoothing used
  // The parts, for reports.
  double contrast_pred = 0.0, contrast_true = 0.0;            // mean-gap Con
  double entropy_pred = 0.0, entropy_true = 0.0;              // nats
  double rms_contrast_pred = 0.0, rms_contrast_true = 0.0;    // std of N(X)
};

Grid normalised(const Grid& x);
// The separable Gaussian S above (sigma in metres; the grid's own dx, dy).
Grid gaussian_smoothed(const Grid& x, double sigma);
// The paper-scale Gradient MSE (smoothed by sigma, then normalised; per metre).
double gradient_mse(const Grid& pred, const Grid& truth, double sigma = kDefaultMetricSigma);
// The cell-unit form: unsmoothed, per-cell differences (a unit step costs 0.5 per neighbour).
double gradient_mse_normalised(const Grid& pred, const Grid& truth);
// Con(N(x)) with the unsafe set U = {N(truth) >= 0.5}.
double contrast(const Grid& x, const Grid& truth);
// H(N(x)) in nats (ln(HW) for a flat map); spatial_entropy_normalised divides by ln(HW).
double spatial_entropy(const Grid& x);
double spatial_entropy_normalised(const Grid& x);
double rms_contrast(const Grid& x);

// Throws UscError when the grids differ in shape.
MapMetrics compare_maps(const Grid& predicted, const Grid& truth, const MetricOptions& o = {});

}  // namespace usc
