#pragma once
// PNG pictures with cairo (docs/cost_maps.md "Pictures"): scenario layouts, cost-map heatmaps with
// a colour bar and the scene drawn on top, and the ground truth | predicted | difference figure.
// Every function returns the PNG bytes; write_png (canvas.h) stores them atomically.
#include <string>

#include "metrics/canvas.h"  // write_png, png_size for the callers
#include "metrics/colormap.h"
#include "metrics/cost_map.h"
#include "metrics/map_metrics.h"
#include "metrics/scene.h"

namespace usc {

struct HeatmapOptions {
  std::string title;
  std::string label;                 // colour-bar caption, e.g. "indicator cost"
  Colormap cmap = Colormap::Viridis;
  double vmin = 0.0, vmax = 0.0;     // colour range; vmin == vmax -> the map's own min and max
  int width = 640;                   // picture width in pixels; the height follows the map's aspect
};

// A layout: placement square, hazards (every shape), goal, buttons, vases, pillars, gremlins
// (with their circle), the car. `size` x `size` pixels.
std::string layout_png(const Scene& scene, const Extents& box, int size, const std::string& title);
// The same picture as raw RGB pixels (frames for videos and the Python module's render()).
RgbImage layout_rgb(const Scene& scene, const Extents& box, int size, const std::string& title);

// A map drawn under a layout's scene instead of the light floor (video overlays). Its colour range
// is fixed by the caller so that colours mean the same in every frame; the scene is then drawn in
// outline, as on the heatmaps. The grid must cover the layout's box.
struct Underlay {
  const Grid* grid = nullptr;
  Colormap cmap = Colormap::Viridis;
  double vmin = 0.0, vmax = 1.0;
};
// What layout_png draws, onto `cr` (a white `size` x `size` picture), optionally over `under`.
// Returns the map's frame so that a caller can draw in world coordinates on top.
Frame draw_layout(cairo_t* cr, const Scene& scene, const Extents& box, int size, const std::string& title,
                  const Underlay* under = nullptr);
// A heatmap of `g` (infinite cells are drawn grey) with the scene's outlines when `scene` is given.
std::string heatmap_png(const Grid& g, const Scene* scene, const HeatmapOptions& opt);
// Ground truth | predicted | difference N(P) - N(T), each with its colour bar, and the metrics.
std::string comparison_png(const Grid& truth, const Grid& predicted, const MapMetrics& m, const Scene* scene,
                           int panel_width, const std::string& title);

}  // namespace usc
