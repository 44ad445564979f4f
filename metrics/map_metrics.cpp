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

// Derivative along one axis at index k of n samples spaced h apart: central inside, one-sided
// at the borders, 0 for a single sample (numpy.gradient with edge_order=1).
template <class F>
double diff(F at, int k, int n, double h) {
  if (n < 2) return 0.0;
  if (k == 0) return (at(1) - at(0)) / h;
  if (k == n - 1) return (at(n - 1) - at(n - 2)) / h;
  return (at(k + 1) - at(k - 1)) / (2.0 * h);
}

double grad_diff_mse(const Grid& p, const Grid& t, double hx, double hy) {
  double sum = 0.0;
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c) {
      const double gx = diff([&](int k) { return p.at(r, k) - t.at(r, k); }, c, p.cols, hx);
      const double gy = diff([&](int k) { return p.at(k, c) - t.at(k, c); }, r, p.rows, hy);
      sum += gx * gx + gy * gy;
    }
  return sum / static_cast<double>(p.v.size());
}

// Normalised 1-D Gaussian taps for sigma in cells, truncated at 4 sigma.
std::vector<double> taps(double sigma_cells) {
  const int half = std::max(1, static_cast<int>(std::ceil(4.0 * sigma_cells)));
  std::vector<double> w(2 * half + 1);
  double s = 0.0;
  for (int i = -half; i <= half; ++i) s += w[i + half] = std::exp(-0.5 * (i / sigma_cells) * (i / sigma_cells));
  for (double& x : w) x /= s;
  return w;
}

double entropy_nats(const Grid& x) {
  const Grid n = normalised(x);
  const size_t cells = n.v.size();
  double total = 0.0;
  for (double v : n.v) total += v;
  if (!(total > 0.0)) return std::log(static_cast<double>(cells));  // flat: uniform over the cells
  double h = 0.0;
  for (double v : n.v)
    if (v > 0.0) {
      const double p = v / total;
      h -= p * std::log(p);
    }
  return h;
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

Grid gaussian_smoothed(const Grid& x, double sigma) {
  if (!(sigma > 0.0)) return x;
  const std::vector<double> wx = taps(sigma / x.dx()), wy = taps(sigma / x.dy());
  const int hx = static_cast<int>(wx.size() / 2), hy = static_cast<int>(wy.size() / 2);
  Grid tmp = x, out = x;
  for (int r = 0; r < x.rows; ++r)
    for (int c = 0; c < x.cols; ++c) {
      double s = 0.0;
      for (int k = -hx; k <= hx; ++k) s += wx[k + hx] * x.at(r, std::clamp(c + k, 0, x.cols - 1));
      tmp.at(r, c) = s;
    }
  for (int r = 0; r < x.rows; ++r)
    for (int c = 0; c < x.cols; ++c) {
      double s = 0.0;
      for (int k = -hy; k <= hy; ++k) s += wy[k + hy] * tmp.at(std::clamp(r + k, 0, x.rows - 1), c);
      out.at(r, c) = s;
    }
  return out;
}

double gradient_mse(const Grid& pred, const Grid& truth, double sigma) {
  check_same(pred, truth);
  const Grid p = normalised(gaussian_smoothed(pred, sigma)), t = normalised(gaussian_smoothed(truth, sigma));
  return grad_diff_mse(p, t, pred.dx(), pred.dy());
}

double gradient_mse_normalised(const Grid& pred, const Grid& truth) {
  check_same(pred, truth);
  return grad_diff_mse(normalised(pred), normalised(truth), 1.0, 1.0);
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

double spatial_entropy(const Grid& x) { return entropy_nats(x); }

double spatial_entropy_normalised(const Grid& x) {
  if (x.v.size() < 2) return 0.0;
  return entropy_nats(x) / std::log(static_cast<double>(x.v.size()));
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

MapMetrics compare_maps(const Grid& pred, const Grid& truth, const MetricOptions& o) {
  check_same(pred, truth);
  MapMetrics m;
  m.sigma = o.sigma;
  m.grad_mse = gradient_mse(pred, truth, o.sigma);
  m.grad_mse_normalised = gradient_mse_normalised(pred, truth);
  m.rms_contrast_pred = rms_contrast(pred);
  m.rms_contrast_true = rms_contrast(truth);
  m.contrast_error = std::abs(m.rms_contrast_pred - m.rms_contrast_true);
  m.contrast_pred = contrast(pred, truth);
  m.contrast_true = contrast(truth, truth);
  m.contrast_error_mean_gap = std::abs(m.contrast_pred - m.contrast_true);
  m.entropy_pred = spatial_entropy(pred);
  m.entropy_true = spatial_entropy(truth);
  m.entropy_error = std::abs(m.entropy_pred - m.entropy_true);
  m.entropy_error_normalised = std::abs(spatial_entropy_normalised(pred) - spatial_entropy_normalised(truth));
  const Grid np = normalised(pred), nt = normalised(truth);
  for (size_t k = 0; k < pred.v.size(); ++k) {
    m.mse += (pred.v[k] - truth.v[k]) * (pred.v[k] - truth.v[k]);
    m.mse_normalised += (np.v[k] - nt.v[k]) * (np.v[k] - nt.v[k]);
  }
  m.mse /= static_cast<double>(pred.v.size());
  m.mse_normalised /= static_cast<double>(pred.v.size());
  return m;
}

}  // namespace usc
