// Piecewise-linear colour maps through published control points (colormap.h).
#include "metrics/colormap.h"

#include <algorithm>
#include <cmath>

namespace usc {
namespace {

// viridis (matplotlib) sampled at 9 evenly spaced points.
constexpr std::array<std::array<int, 3>, 9> kViridis = {{
    {68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142}, {33, 144, 141},
    {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}}};
// RdBu reversed (ColorBrewer), 7 evenly spaced points, white in the middle.
constexpr std::array<std::array<int, 3>, 7> kDiverging = {{
    {33, 102, 172}, {103, 169, 207}, {209, 229, 240}, {247, 247, 247},
    {253, 219, 199}, {239, 138, 98}, {178, 24, 43}}};

template <size_t N>
Rgb lerp(const std::array<std::array<int, 3>, N>& pts, double t) {
  const double x = t * (N - 1);
  const int i = std::min(static_cast<int>(N) - 2, static_cast<int>(std::floor(x)));
  const double f = x - i;
  Rgb c;
  c.r = ((1 - f) * pts[i][0] + f * pts[i + 1][0]) / 255.0;
  c.g = ((1 - f) * pts[i][1] + f * pts[i + 1][1]) / 255.0;
  c.b = ((1 - f) * pts[i][2] + f * pts[i + 1][2]) / 255.0;
  return c;
}

}  // namespace

Rgb colormap(Colormap m, double t) {
  if (std::isnan(t)) return {0.5, 0.5, 0.5};
  t = std::clamp(t, 0.0, 1.0);
  return m == Colormap::Viridis ? lerp(kViridis, t) : lerp(kDiverging, t);
}

}  // namespace usc
