#pragma once
// Colour maps for the heatmaps: perceptually uniform viridis for costs and distances, and a
// blue-white-red diverging map (0 = white) for differences. Colours are 8-bit sRGB.
#include <array>

namespace usc {

enum class Colormap { Viridis, Diverging };
struct Rgb { double r, g, b; };  // 0..1

// t in [0, 1] (clamped; NaN -> grey). For Diverging, t = 0.5 is white.
Rgb colormap(Colormap m, double t);

}  // namespace usc
