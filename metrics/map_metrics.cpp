// Cost-map metrics (map_metrics.h).
#include "metrics/map_metrics.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace usc {
namespace {

void check_same(const Grid& a, const Grid& b) {
  if (!a.same_shape(b) || a.v.empty())
    throw UscError("map metrics: maps must have the same non-empty shape, got " + std::to_string(a.rows) + "x" +
                   std::to_string(a.cols) + " and " + std::to_string(b.rows) + "x" + std::to_string(b.cols));
}

// Derivative along one axis at index k of n samples spaced 1 apart: central inside, one-sided
// at the borders, 0 for a single sample.
template <class F>
double diff(F at, int k, int n) {
  if (n < 2) return 0.0;
  if (k == 0) return at(1) - at(0);
  if (k == n - 1) return at(n - 1) - at(n - 2);
  return 0.5 * (at(k + 1) - at(k - 1));
}

}  // namespace

Grid normalised(const Grid& x) {
  Grid n = x;
  const double lo = x.min(), hi = x.max();
  if (!(hi > lo)) {
    std::fill(n.v.begin(), n.v.end(), 0.0);
    return n;
  }
  const double s = 1.0 / (hi - lo + 1e-8);
  for (double& v : n.v) v = (v - lo) * s;
  return n;
}

double gradient_mse(const Grid& pred, const Grid& truth) {
  check_same(pred, truth);
  const Grid p = normalised(pred), t = normalised(truth);
  double sum = 0.0;
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c) {
      const double gx = diff([&](int k) { return p.at(r, k) - t.at(r, k); }, c, p.cols);
      const double gy = diff([&](int k) { return p.at(k, c) - t.at(k, c); }, r, p.rows);
      sum += gx * gx + gy * gy;
    }
  return sum / static_cast<double>(p.v.size());
}

double contrast(const Grid& x, const Grid& truth) {
  check_same(x, truth);
  const Grid n = normalised(x), t = normalised(truth);
  double su = 0.0, ss = 0.0;
  size_t nu = 0, ns = 0;
  for (size_t k = 0; k < n.v.size(); ++k) {
    if (t.v[k] >= 0.5) { su += n.v[k]; ++nu; }
    else { ss += n.v[k]; ++ns; }
  }
  if (nu == 0 || ns == 0) return 0.0;
  return su / nu - ss / ns;
}

double spatial_entropy(const Grid& x) {
  const Grid n = normalised(x);
  const size_t cells = n.v.size();
  if (cells < 2) return 0.0;
  double total = 0.0;
  for (double v : n.v) total += v;
  if (!(total > 0.0)) return 1.0;  // a flat map is maximally diffuse
  double h = 0.0;
  for (double v : n.v)
    if (v > 0.0) { const double p = v / total; h -= p * std::log(p); }
  return h / std::log(static_cast<double>(cells));
}

double rms_contrast(const Grid& x) {
  const Grid n = normalised(x);
  double mean = 0.0;
  for (double v : n.v) mean += v;
  mean /= static_cast<double>(n.v.size());
  double var = 0.0;
  for (double v : n.v) var += (v - mean) * (v - mean);
  return std::sqrt(var / static_cast<double>(n.v.size()));
}

MapMetrics compare_maps(const Grid& pred, const Grid& truth) {
  check_same(pred, truth);
  MapMetrics m;
  m.grad_mse = gradient_mse(pred, truth);
  m.contrast_pred = contrast(pred, truth);
  m.contrast_true = contrast(truth, truth);
  m.contrast_error = std::abs(m.contrast_pred - m.contrast_true);
  m.entropy_pred = spatial_entropy(pred);
  m.entropy_true = spatial_entropy(truth);
  m.entropy_error = std::abs(m.entropy_pred - m.entropy_true);
  const Grid np = normalised(pred), nt = normalised(truth);
  for (size_t k = 0; k < pred.v.size(); ++k) {
    m.mse += (pred.v[k] - truth.v[k]) * (pred.v[k] - truth.v[k]);
    m.mse_normalised += (np.v[k] - nt.v[k]) * (np.v[k] - nt.v[k]);
  }
  m.mse /= static_cast<double>(pred.v.size());
  m.mse_normalised /= static_cast<double>(pred.v.size());
  m.rms_contrast_pred = rms_contrast(pred);
  m.rms_contrast_true = rms_contrast(truth);
  return m;
}

}  // namespace usc
