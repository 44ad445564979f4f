#include "metrics/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "common/atomic_file.h"
#include "common/error.h"

namespace usc {
namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int len) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), len);
  return CAIRO_STATUS_SUCCESS;
}

cairo_surface_t* rgb_surface(int w, int h) {
  if (w < 16 || h < 16 || w > 16384 || h > 16384)
    throw UscError("png: picture size " + std::to_string(w) + "x" + std::to_string(h) +
                   " out of range (16..16384 pixels per side)");
  return cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
}

void select_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

std::string step_label(double v, double step) {
  char buf[32];
  if (std::fabs(v) >= 1e4 && step >= 1000) std::snprintf(buf, sizeof buf, "%gk", v / 1000.0);
  else if (step >= 1) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(std::ceil(-std::log10(step))), v);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------- the picture and PNG files

Canvas::Canvas(int width, int height)
    : width_(width),
      height_(height),
      surface_(rgb_surface(width, height), cairo_surface_destroy),
      cr_(cairo_create(surface_.get()), cairo_destroy) {
  set_rgb(cr(), 1, 1, 1);
  cairo_paint(cr());
}

std::string Canvas::png() const {
  cairo_surface_flush(surface_.get());
  std::string out;
  if (cairo_surface_write_to_png_stream(surface_.get(), append_bytes, &out) != CAIRO_STATUS_SUCCESS)
    throw UscError("png: cairo could not encode the picture");
  return out;
}

RgbImage Canvas::rgb() const {
  cairo_surface_flush(surface_.get());
  RgbImage img;
  img.width = width_;
  img.height = height_;
  img.pixels.resize(static_cast<size_t>(width_) * height_ * 3);
  const unsigned char* data = cairo_image_surface_get_data(surface_.get());
  const int stride = cairo_image_surface_get_stride(surface_.get());
  uint8_t* out = img.pixels.data();
  for (int y = 0; y < height_; ++y) {
    // RGB24 keeps each pixel in a native-endian uint32 as 0x00RRGGBB.
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < width_; ++x) {
      *out++ = static_cast<uint8_t>(row[x] >> 16);
      *out++ = static_cast<uint8_t>(row[x] >> 8);
      *out++ = static_cast<uint8_t>(row[x]);
    }
  }
  return img;
}

void Canvas::save_png(const std::string& path) const { write_png(path, png()); }

void write_png(const std::string& path, const std::string& png_bytes) {
  try {
    write_file_atomic(path, png_bytes);
  } catch (const UscError& e) {
    std::string why = e.what();
    if (why.compare(0, path.size() + 2, path + ": ") == 0) why.erase(0, path.size() + 2);
    throw UscError(path + ": cannot write PNG (" + why + ")");
  }
}

bool png_size(const std::string& b, int& width, int& height) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || std::memcmp(b.data(), sig, 8) != 0 || b.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](size_t off) {
    return (static_cast<uint32_t>(static_cast<unsigned char>(b[off])) << 24) |
           (static_cast<uint32_t>(static_cast<unsigned char>(b[off + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<unsigned char>(b[off + 2])) << 8) |
           static_cast<uint32_t>(static_cast<unsigned char>(b[off + 3]));
  };
  width = static_cast<int>(be32(16));
  height = static_cast<int>(be32(20));
  return true;
}

// ---------------------------------------------------------------- text

void set_rgb(cairo_t* cr, double r, double g, double b, double a) { cairo_set_source_rgba(cr, r, g, b, a); }

void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size, double align, bool bold) {
  select_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

void draw_text_up(cairo_t* cr, double x, double y, const std::string& s, double size) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -M_PI / 2);
  draw_text(cr, 0, 0, s, size, 0.5);
  cairo_restore(cr);
}

double text_advance(cairo_t* cr, const std::string& s, double size, bool bold) {
  select_font(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// ---------------------------------------------------------------- axes

std::vector<Tick> integer_ticks(double lo, double hi) {
  std::vector<Tick> t;
  for (int k = static_cast<int>(std::ceil(lo)); k <= static_cast<int>(std::floor(hi)); ++k)
    t.push_back({static_cast<double>(k), std::to_string(k)});
  return t;
}

std::vector<Tick> step_ticks(double lo, double hi, int about) {
  double step = 1.0;
  const double raw = (hi - lo) / std::max(about, 1);
  if (raw > 0 && std::isfinite(raw)) {
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    step = 10 * p;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (m * p >= raw) { step = m * p; break; }
  }
  std::vector<Tick> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back({v, step_label(std::fabs(v) < 1e-12 ? 0.0 : v, step)});
  return t;
}

void draw_frame(cairo_t* cr, const Frame& f, const Rgb& ink) {
  set_rgb(cr, ink);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.x0, f.y0, f.w, f.h);
  cairo_stroke(cr);
}

void draw_ticks(cairo_t* cr, const Frame& f, const std::vector<Tick>& x, const std::vector<Tick>& y,
                const AxisStyle& s) {
  cairo_set_line_width(cr, 1.0);
  for (const Tick& t : x) {
    const double px = f.px(t.at);
    if (s.grid) {
      set_rgb(cr, s.grid_ink);
      cairo_move_to(cr, px, f.y0); cairo_line_to(cr, px, f.y0 + f.h); cairo_stroke(cr);
    }
    set_rgb(cr, s.ink);
    if (s.mark > 0) { cairo_move_to(cr, px, f.y0 + f.h); cairo_line_to(cr, px, f.y0 + f.h + s.mark); cairo_stroke(cr); }
    draw_text(cr, px, f.y0 + f.h + 4 + s.font, t.label, s.font, 0.5);
  }
  for (const Tick& t : y) {
    const double py = f.py(t.at);
    if (s.grid) {
      set_rgb(cr, s.grid_ink);
      cairo_move_to(cr, f.x0, py); cairo_line_to(cr, f.x0 + f.w, py); cairo_stroke(cr);
    }
    set_rgb(cr, s.ink);
    if (s.mark > 0) { cairo_move_to(cr, f.x0 - s.mark, py); cairo_line_to(cr, f.x0, py); cairo_stroke(cr); }
    draw_text(cr, f.x0 - 6, py + 0.35 * s.font, t.label, s.font, 1.0);
  }
}

}  // namespace usc
