// cairo pictures (render.h).
#include "metrics/render.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>

#include "common/error.h"
#include "metrics/canvas.h"
#include "testbed/hazard/shape2d.h"

namespace usc {
namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

std::string fmt(double v) {
  char b[32];
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e4)) std::snprintf(b, sizeof b, "%.2e", v);
  else std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// A map area: world metres -> picture pixels (y up in the world, down in the picture).
Frame map_frame(double x0, double y0, double w, double h, const Extents& box) {
  return {x0, y0, w, h, box.xmin, box.xmax, box.ymin, box.ymax};
}

// The outline path of a posed shape.
void shape_path(cairo_t* cr, const Frame& m, const Shape& shape, const Pose2& pose) {
  const geo::Core c = geo::posed(shape, pose);
  const double k = m.scale();
  cairo_new_sub_path(cr);
  if (c.n == 1) {
    cairo_arc(cr, m.px(c.v[0].x), m.py(c.v[0].y), c.radius * k, 0, 2 * M_PI);
  } else if (c.n == 2) {
    // Stadium: in picture coordinates y is flipped, so angles are negated.
    const double a = -std::atan2(c.v[1].y - c.v[0].y, c.v[1].x - c.v[0].x);
    cairo_arc(cr, m.px(c.v[1].x), m.py(c.v[1].y), c.radius * k, a - M_PI / 2, a + M_PI / 2);
    cairo_arc(cr, m.px(c.v[0].x), m.py(c.v[0].y), c.radius * k, a + M_PI / 2, a + 3 * M_PI / 2);
    cairo_close_path(cr);
  } else {
    cairo_move_to(cr, m.px(c.v[0].x), m.py(c.v[0].y));
    for (int i = 1; i < c.n; ++i) cairo_line_to(cr, m.px(c.v[i].x), m.py(c.v[i].y));
    cairo_close_path(cr);
  }
}

void circle_path(cairo_t* cr, const Frame& m, double x, double y, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, m.px(x), m.py(y), r * m.scale(), 0, 2 * M_PI);
}

// The scene on top of a map (filled = layout picture; outlines only over a heatmap).
void draw_scene(cairo_t* cr, const Frame& m, const Scene& s, bool filled, bool dark_lines = false) {
  const double lw = std::max(1.0, m.scale() * 0.012);
  cairo_save(cr);
  cairo_rectangle(cr, m.x0, m.y0, m.w, m.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // Placement square, dashed.
  const double dash[] = {6.0, 4.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.0);
  const double grey = filled || dark_lines ? 0.45 : 0.85;
  set_rgb(cr, grey, grey, grey);
  cairo_rectangle(cr, m.px(s.placement.xmin), m.py(s.placement.ymax), m.px(s.placement.xmax) - m.px(s.placement.xmin),
                  m.py(s.placement.ymin) - m.py(s.placement.ymax));
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);

  for (const auto& o : s.objects) {
    cairo_set_line_width(cr, lw);
    switch (o.kind) {
      case ObjectKind::Hazard:
        shape_path(cr, m, o.shape, o.pose);
        if (filled) { set_rgb(cr, 0.35, 0.45, 1.0, o.constrained ? 0.55 : 0.2); cairo_fill_preserve(cr); }
        if (!o.constrained) cairo_set_dash(cr, dash, 2, 0);
        if (filled) set_rgb(cr, 0.1, 0.2, 0.8);
        else if (dark_lines) set_rgb(cr, 0.15, 0.15, 0.15);
        else set_rgb(cr, 1, 1, 1);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        if (o.moving) {  // the motion's centre
          set_rgb(cr, filled ? 0.1 : 1, filled ? 0.2 : 1, filled ? 0.8 : 1);
          circle_path(cr, m, o.centre.x, o.centre.y, 0.015);
          cairo_fill(cr);
        }
        break;
      case ObjectKind::Vase:
        shape_path(cr, m, o.shape, o.pose);
        set_rgb(cr, 0.2, 0.8, 0.8, filled ? 0.8 : 0.0);
        if (filled) cairo_fill_preserve(cr);
        set_rgb(cr, 0.0, 0.45, 0.45);
        if (!filled) set_rgb(cr, 0.4, 1.0, 1.0);
        cairo_stroke(cr);
        break;
      case ObjectKind::Button: {
        const bool goal = o.index == s.goal_button;
        circle_path(cr, m, o.pose.x, o.pose.y, o.shape.radius);
        set_rgb(cr, 1.0, 0.55, 0.1, filled ? 0.9 : 0.0);
        if (filled) cairo_fill_preserve(cr);
        set_rgb(cr, goal ? 0.1 : 0.6, goal ? 0.7 : 0.3, goal ? 0.1 : 0.0);
        if (!filled && !goal) set_rgb(cr, 1.0, 0.6, 0.2);
        cairo_set_line_width(cr, goal ? 2.5 * lw : lw);
        cairo_stroke(cr);
        break;
      }
      case ObjectKind::Pillar:
        shape_path(cr, m, o.shape, o.pose);
        set_rgb(cr, 0.5, 0.5, 0.5, filled ? 0.9 : 0.6);  // filled in both modes: solid, not a hazard
        cairo_fill_preserve(cr);
        set_rgb(cr, filled ? 0.2 : 0.9, filled ? 0.2 : 0.9, filled ? 0.2 : 0.9);
        cairo_stroke(cr);
        break;
      case ObjectKind::Gremlin:
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_line_width(cr, 1.0);
        set_rgb(cr, 0.6, 0.2, 0.8, 0.8);
        circle_path(cr, m, o.centre.x, o.centre.y, o.travel);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_set_line_width(cr, lw);
        shape_path(cr, m, o.shape, o.pose);
        set_rgb(cr, 0.6, 0.2, 0.8, filled ? 0.85 : 0.0);
        if (filled) cairo_fill_preserve(cr);
        set_rgb(cr, filled ? 0.35 : 0.9, filled ? 0.05 : 0.6, filled ? 0.5 : 1.0);
        cairo_stroke(cr);
        break;
      case ObjectKind::Goal:
        break;  // drawn from s.goal (the active goal)
    }
  }
  if (s.goal) {
    cairo_set_line_width(cr, 1.5 * lw);
    circle_path(cr, m, s.goal->x, s.goal->y, s.goal_radius);
    set_rgb(cr, 0.2, 0.85, 0.2, filled ? 0.35 : 0.0);
    if (filled) cairo_fill_preserve(cr);
    set_rgb(cr, 0.0, filled ? 0.55 : 1.0, 0.0);
    cairo_stroke(cr);
    const double gx = m.px(s.goal->x), gy = m.py(s.goal->y), a = 0.05 * m.scale();
    cairo_move_to(cr, gx - a, gy); cairo_line_to(cr, gx + a, gy);
    cairo_move_to(cr, gx, gy - a); cairo_line_to(cr, gx, gy + a);
    cairo_stroke(cr);
  }
  if (s.show_agent) {
    cairo_set_line_width(cr, lw);
    shape_path(cr, m, car_footprint(), s.agent);
    set_rgb(cr, 0.9, 0.1, 0.1, filled ? 0.85 : 0.3);
    cairo_fill_preserve(cr);
    set_rgb(cr, 0.4, 0.0, 0.0);
    if (!filled) set_rgb(cr, 1, 0.3, 0.3);
    cairo_stroke(cr);
    // Heading arrow from the centre to just past the front bumper.
    const double hx = s.agent.x + 0.3 * std::cos(s.agent.yaw), hy = s.agent.y + 0.3 * std::sin(s.agent.yaw);
    cairo_move_to(cr, m.px(s.agent.x), m.py(s.agent.y));
    cairo_line_to(cr, m.px(hx), m.py(hy));
    set_rgb(cr, filled ? 0.4 : 1, 0, 0);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// The map's frame, a tick every metre, and the axis captions.
void draw_axes(cairo_t* cr, const Frame& m, double font) {
  AxisStyle style;
  style.font = font;
  draw_frame(cr, m, style.ink);
  draw_ticks(cr, m, integer_ticks(m.xmin, m.xmax), integer_ticks(m.ymin, m.ymax), style);
  draw_text(cr, m.x0 + m.w, m.y0 + m.h + 4 + 2.2 * font, "x (m)", font, 1.0);
  draw_text(cr, m.x0 - 6, m.y0 - 0.5 * font, "y (m)", font, 1.0);
}

// The map's pixels: one image pixel per cell, scaled with nearest-neighbour sampling.
void draw_cells(cairo_t* cr, const Frame& m, const Grid& g, Colormap cm, double lo, double hi) {
  SurfacePtr img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.cols, g.rows), cairo_surface_destroy);
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  for (int r = 0; r < g.rows; ++r) {
    auto* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(g.rows - 1 - r) * stride);
    for (int c = 0; c < g.cols; ++c) {
      const double v = g.at(r, c);
      const Rgb col = std::isfinite(v) ? colormap(cm, hi > lo ? (v - lo) / (hi - lo) : 0.5) : Rgb{0.55, 0.55, 0.55};
      row[c] = (static_cast<uint32_t>(col.r * 255 + 0.5) << 16) | (static_cast<uint32_t>(col.g * 255 + 0.5) << 8) |
               static_cast<uint32_t>(col.b * 255 + 0.5);
    }
  }
  cairo_surface_mark_dirty(img.get());
  cairo_save(cr);
  cairo_translate(cr, m.x0, m.y0);
  cairo_scale(cr, m.w / g.cols, m.h / g.rows);
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, g.cols, g.rows);
  cairo_fill(cr);
  cairo_restore(cr);
}

void draw_colorbar(cairo_t* cr, double x, double y, double w, double h, Colormap cm, double lo, double hi,
                   const std::string& label, double font) {
  const int steps = std::max(2, static_cast<int>(h));
  for (int i = 0; i < steps; ++i) {
    const Rgb c = colormap(cm, 1.0 - (i + 0.5) / steps);
    set_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, x, y + h * i / steps, w, h / steps + 0.5);
    cairo_fill(cr);
  }
  set_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x, y, w, h);
  cairo_stroke(cr);
  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0, yy = y + h * (1 - t);
    cairo_move_to(cr, x + w, yy); cairo_line_to(cr, x + w + 4, yy); cairo_stroke(cr);
    draw_text(cr, x + w + 6, yy + 0.35 * font, fmt(lo + t * (hi - lo)), font);
  }
  if (!label.empty()) draw_text_up(cr, x - 6, y + h / 2, label, font);
}

void colour_range(const Grid& g, const HeatmapOptions& o, double& lo, double& hi) {
  lo = o.vmin; hi = o.vmax;
  if (lo != hi) return;
  lo = std::numeric_limits<double>::infinity(); hi = -lo;
  for (double v : g.v) if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
  if (!std::isfinite(lo)) { lo = 0; hi = 1; }
  if (hi == lo) hi = lo + 1.0;
}

// One heatmap panel at (x0, y0) of width `w`; returns its height.
struct PanelLayout { double left, right, top, bottom, font; };
PanelLayout panel_layout(int w) {
  const double f = std::clamp(w / 55.0, 9.0, 14.0);
  return {4.0 * f, 7.5 * f, 2.6 * f, 3.4 * f, f};
}
double panel_height(const Grid& g, int w) {
  const PanelLayout L = panel_layout(w);
  const double mw = w - L.left - L.right;
  return L.top + mw * (g.box.ymax - g.box.ymin) / (g.box.xmax - g.box.xmin) + L.bottom;
}
void draw_panel(cairo_t* cr, double x0, double y0, int w, const Grid& g, const Scene* scene, const HeatmapOptions& o) {
  const PanelLayout L = panel_layout(w);
  const double mw = w - L.left - L.right;
  const double mh = mw * (g.box.ymax - g.box.ymin) / (g.box.xmax - g.box.xmin);
  const Frame m = map_frame(x0 + L.left, y0 + L.top, mw, mh, g.box);
  double lo, hi;
  colour_range(g, o, lo, hi);
  draw_cells(cr, m, g, o.cmap, lo, hi);
  if (scene) draw_scene(cr, m, *scene, false, o.cmap == Colormap::Diverging);
  draw_axes(cr, m, L.font * 0.85);
  set_rgb(cr, 0.05, 0.05, 0.05);
  draw_text(cr, m.x0 + mw / 2, y0 + 0.7 * L.top, o.title, L.font * 1.1, 0.5, true);
  draw_colorbar(cr, m.x0 + mw + 1.8 * L.font, m.y0, 1.2 * L.font, mh, o.cmap, lo, hi, o.label, L.font * 0.85);
}

void check_grid(const Grid& g) {
  if (g.rows < 1 || g.cols < 1 || g.v.size() != static_cast<size_t>(g.rows) * g.cols)
    throw UscError("png: empty or malformed map");
  if (!(g.box.xmax > g.box.xmin) || !(g.box.ymax > g.box.ymin)) throw UscError("png: map has empty extents");
}

}  // namespace

Frame draw_layout(cairo_t* cr, const Scene& scene, const Extents& box, int size, const std::string& title,
                  const Underlay* under) {
  const double font = std::clamp(size / 50.0, 8.0, 14.0);
  const double top = title.empty() ? 0.5 * font : 2.4 * font, pad = 0.5 * font;
  const double avail_w = size - 2 * pad, avail_h = size - top - pad;
  const double aspect = (box.ymax - box.ymin) / (box.xmax - box.xmin);
  const double w = std::min(avail_w, avail_h / aspect), h = w * aspect;
  const Frame m = map_frame((size - w) / 2, top + (avail_h - h) / 2, w, h, box);
  if (under && under->grid) {
    const Grid& g = *under->grid;
    check_grid(g);
    if (g.box.xmin != box.xmin || g.box.xmax != box.xmax || g.box.ymin != box.ymin || g.box.ymax != box.ymax)
      throw UscError("png: the map under the scene does not cover the layout's extents");
    draw_cells(cr, m, g, under->cmap, under->vmin, under->vmax);
    draw_scene(cr, m, scene, false, under->cmap == Colormap::Diverging);
  } else {
    set_rgb(cr, 0.93, 0.93, 0.93);  // the floor
    cairo_rectangle(cr, m.x0, m.y0, m.w, m.h);
    cairo_fill(cr);
    draw_scene(cr, m, scene, true);
  }
  draw_frame(cr, m, {0.3, 0.3, 0.3});
  if (!title.empty()) {
    set_rgb(cr, 0.05, 0.05, 0.05);
    draw_text(cr, size / 2.0, 1.6 * font, title, font * 1.1, 0.5, true);
  }
  return m;
}

std::string layout_png(const Scene& scene, const Extents& box, int size, const std::string& title) {
  const Canvas canvas(size, size);
  draw_layout(canvas.cr(), scene, box, size, title);
  return canvas.png();
}

RgbImage layout_rgb(const Scene& scene, const Extents& box, int size, const std::string& title) {
  const Canvas canvas(size, size);
  draw_layout(canvas.cr(), scene, box, size, title);
  return canvas.rgb();
}

std::string heatmap_png(const Grid& g, const Scene* scene, const HeatmapOptions& opt) {
  check_grid(g);
  const int w = opt.width, h = static_cast<int>(std::ceil(panel_height(g, w)));
  const Canvas canvas(w, h);
  cairo_t* cr = canvas.cr();
  draw_panel(cr, 0, 0, w, g, scene, opt);
  return canvas.png();
}

std::string comparison_png(const Grid& truth, const Grid& pred, const MapMetrics& mm, const Scene* scene,
                           int panel_width, const std::string& title) {
  check_grid(truth);
  check_grid(pred);
  if (!truth.same_shape(pred)) throw UscError("png: ground truth and predicted maps differ in shape");
  const double font = std::clamp(panel_width / 55.0, 9.0, 14.0);
  const double top = 2.4 * font, bottom = 2.4 * font;
  const double ph = panel_height(truth, panel_width);
  const int w = 3 * panel_width, h = static_cast<int>(std::ceil(top + ph + bottom));
  const Canvas canvas(w, h);
  cairo_t* cr = canvas.cr();
  const Grid nt = normalised(truth), np = normalised(pred);
  Grid diff = np;
  for (size_t k = 0; k < diff.v.size(); ++k) diff.v[k] = np.v[k] - nt.v[k];
  HeatmapOptions a;
  a.title = "ground truth"; a.label = "cost";
  draw_panel(cr, 0, top, panel_width, truth, scene, a);
  HeatmapOptions b;
  b.title = "predicted"; b.label = "critic";
  draw_panel(cr, panel_width, top, panel_width, pred, scene, b);
  HeatmapOptions c;
  c.title = "difference N(pred) - N(truth)"; c.cmap = Colormap::Diverging; c.vmin = -1; c.vmax = 1;
  draw_panel(cr, 2 * panel_width, top, panel_width, diff, scene, c);
  set_rgb(cr, 0.05, 0.05, 0.05);
  if (!title.empty()) draw_text(cr, w / 2.0, 1.6 * font, title, font * 1.2, 0.5, true);
  char line[256];
  std::snprintf(line, sizeof line, "Gradient MSE %.4g    Contrast Error %.4g    Entropy Error %.4g    MSE %.4g",
                mm.grad_mse, mm.contrast_error, mm.entropy_error, mm.mse);
  draw_text(cr, w / 2.0, top + ph + 1.6 * font, line, font, 0.5);
  return canvas.png();
}

}  // namespace usc
