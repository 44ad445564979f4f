#include "metrics/report_picture.h"

#include <algorithm>

#include "metrics/render.h"
#include "metrics/scene.h"

namespace usc {

std::string report_png(const CarEnv& env, const ClearanceGrid& grid, const Path& path, double margin, int size,
                       const std::string& title) {
  Grid g(grid.rows(), grid.cols(), grid.box());
  for (int k = 0; k < grid.size(); ++k) g.v[static_cast<size_t>(k)] = std::max(0.0f, grid.raw(k));
  Underlay under;
  under.grid = &g;
  under.cmap = Colormap::Viridis;
  under.vmin = 0.0;
  under.vmax = grid.cap();
  const Canvas canvas(size, size);
  cairo_t* cr = canvas.cr();
  const Frame f = draw_layout(cr, scene_from_env(env), grid.box(), size, title, &under);
  // Where the car's centre may not go: shaded, so the free corridors read at a glance.
  set_rgb(cr, 0.0, 0.0, 0.0, 0.35);
  const double cw = f.scale() * grid.cell();
  for (int k = 0; k < grid.size(); ++k) {
    if (grid.effective(k) >= margin) continue;
    const int r = k / grid.cols(), c = k % grid.cols();
    cairo_rectangle(cr, f.px(grid.x(c)) - 0.5 * cw, f.py(grid.y(r)) - 0.5 * cw, cw, cw);
  }
  cairo_fill(cr);
  if (path.points.size() >= 2) {
    for (int pass = 0; pass < 2; ++pass) {  // a white casing under the red line
      cairo_set_line_width(cr, pass == 0 ? 5.0 : 2.5);
      pass == 0 ? set_rgb(cr, 1.0, 1.0, 1.0, 0.9) : set_rgb(cr, 0.85, 0.1, 0.1);
      cairo_move_to(cr, f.px(path.points[0].x), f.py(path.points[0].y));
      for (size_t i = 1; i < path.points.size(); ++i) cairo_line_to(cr, f.px(path.points[i].x), f.py(path.points[i].y));
      cairo_stroke(cr);
    }
  }
  return canvas.png();
}

}  // namespace usc
