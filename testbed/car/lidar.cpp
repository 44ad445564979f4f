#include "testbed/car/lidar.h"

#include <algorithm>
#include <cmath>

namespace usc {

double lidar_angle(double fx, double ly) {
  // Reference body frame: x = car's left, y = backwards.
  double a = std::atan2(-fx, ly);
  if (a < 0.0) a += 2.0 * M_PI;
  if (a >= 2.0 * M_PI) a -= 2.0 * M_PI;
  return a;
}

void pseudo_lidar_add(double* bins, int n, double max_dist, bool alias, double fx, double ly) {
  const double dist = std::sqrt(fx * fx + ly * ly);
  const double s = std::max(0.0, max_dist - dist) / max_dist;
  if (s <= 0.0) return;
  const double width = 2.0 * M_PI / n;
  const double angle = lidar_angle(fx, ly);
  int bin = static_cast<int>(angle / width);
  if (bin >= n) bin = n - 1;
  bins[bin] = std::max(bins[bin], s);
  if (alias) {
    const double a = (angle - bin * width) / width;
    const int up = (bin + 1) % n, down = (bin + n - 1) % n;
    bins[up] = std::max(bins[up], a * s);
    bins[down] = std::max(bins[down], (1.0 - a) * s);
  }
}

double lidar_bin_centre_heading(int k, int n) {
  const double ref = (k + 0.5) * 2.0 * M_PI / n;
  return ref + 0.5 * M_PI;  // reference direction (cos a, sin a) = (left, back) -> heading angle a + pi/2
}

}  // namespace usc
