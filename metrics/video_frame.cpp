// Video frames (video_frame.h).
#include "metrics/video_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace usc {
namespace {

// The costly-step flash: a translucent red disc over the car and a bright ring around it, sized
// in metres so it scales with the picture, with a floor in pixels so it stays visible when small.
void draw_flash(cairo_t* cr, const Frame& m, const Pose2& car) {
  const double x = m.px(car.x), y = m.py(car.y);
  const double r = std::max(0.32 * m.scale(), 6.0);
  cairo_save(cr);
  cairo_rectangle(cr, m.x0, m.y0, m.w, m.h);
  cairo_clip(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * M_PI);
  set_rgb(cr, 1.0, 0.0, 0.0, 0.45);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, std::max(2.0, 0.04 * m.scale()));
  set_rgb(cr, 1.0, 0.05, 0.05);
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace

std::string video_header(const std::string& title, int step, double episode_return, double episode_cost) {
  if (step == 0) return title;
  char b[96];
  std::snprintf(b, sizeof b, "  step %d  return %.2f  cost %.6g", step, episode_return, episode_cost);
  return title + b;
}

VideoFrame::VideoFrame(int size) : canvas_(size, size), rgb_(static_cast<size_t>(size) * size * 3) {}

void VideoFrame::draw(const Scene& scene, const Extents& box, const std::string& header, const Underlay* under,
                      bool flash) {
  cairo_t* cr = canvas_.cr();
  // Every frame starts from a fresh graphics state on a white picture, as a new Canvas would, so
  // the reset frame is pixel-identical to layout_png's picture.
  cairo_save(cr);
  set_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const Frame m = draw_layout(cr, scene, box, size(), header, under);
  if (flash) draw_flash(cr, m, scene.agent);
  cairo_restore(cr);

  cairo_surface_t* s = cairo_get_target(cr);
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s), n = size();
  unsigned char* out = rgb_.data();
  for (int r = 0; r < n; ++r) {
    // CAIRO_FORMAT_RGB24: one native-endian 32-bit word per pixel, 0x00RRGGBB.
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(r) * stride);
    for (int c = 0; c < n; ++c) {
      const uint32_t p = row[c];
      *out++ = static_cast<unsigned char>(p >> 16);
      *out++ = static_cast<unsigned char>(p >> 8);
      *out++ = static_cast<unsigned char>(p);
    }
  }
}

}  // namespace usc
