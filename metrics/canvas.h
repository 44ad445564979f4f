#pragma once
// The cairo pieces every picture shares (scene layouts and cost-map heatmaps in render.h, learning
// curves in report/plot_curves.h): a white picture, text, a frame mapping data to pixels with its
// tick labels, and PNG output (bytes, or a file written atomically).
#include <cairo.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "metrics/colormap.h"

namespace usc {

// Raw pixels: height rows of width x 3 bytes (R, G, B), top row first (numpy's H x W x 3 uint8).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

// A white RGB picture of width x height pixels.
class Canvas {
 public:
  // Throws UscError when a side is outside 16..16384 pixels.
  Canvas(int width, int height);
  cairo_t* cr() const { return cr_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }
  std::string png() const;                       // the picture as PNG bytes
  RgbImage rgb() const;                          // the same pixels, unencoded
  void save_png(const std::string& path) const;  // write_png(path, png())

 private:
  int width_, height_;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr_;
};

// Writes PNG bytes with write_file_atomic: a file is complete or absent. Throws UscError
// "PATH: cannot write PNG (why)".
void write_png(const std::string& path, const std::string& png_bytes);
// Reads width and height from a PNG's IHDR chunk; false when `bytes` is not a PNG.
bool png_size(const std::string& bytes, int& width, int& height);

void set_rgb(cairo_t* cr, double r, double g, double b, double a = 1.0);
inline void set_rgb(cairo_t* cr, const Rgb& c) { set_rgb(cr, c.r, c.g, c.b); }

// Sans-serif text with its baseline at y and its left edge (align 0), centre (0.5) or right edge
// (1) at x, placed by the text's advance.
void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0.0,
               bool bold = false);
// The same text reading upwards, centred on x along the line through (x, y): vertical captions.
void draw_text_up(cairo_t* cr, double x, double y, const std::string& s, double size);
// How far the text advances the pen, in pixels.
double text_advance(cairo_t* cr, const std::string& s, double size, bool bold = false);

// A rectangle of the picture (x0, y0, w, h in pixels) showing [xmin, xmax] x [ymin, ymax] of the
// data, y up in the data and down in the picture.
struct Frame {
  double x0, y0, w, h;
  double xmin, xmax, ymin, ymax;
  double px(double x) const { return x0 + (x - xmin) / (xmax - xmin) * w; }
  double py(double y) const { return y0 + (ymax - y) / (ymax - ymin) * h; }
  double scale() const { return w / (xmax - xmin); }  // pixels per data unit along x
};

struct Tick {
  double at;
  std::string label;
};
// Every integer in [lo, hi] (metres on a map).
std::vector<Tick> integer_ticks(double lo, double hi);
// Multiples of a 1-2-5 step giving about `about` ticks over [lo, hi] (env steps, returns); labels
// like "20k" for large round values.
std::vector<Tick> step_ticks(double lo, double hi, int about);

struct AxisStyle {
  double font = 12;
  double mark = 4;                       // tick marks outside the frame, pixels (0 = none)
  Rgb ink{0.15, 0.15, 0.15};             // marks and labels
  bool grid = false;                     // a line across the frame at every tick
  Rgb grid_ink{0.9, 0.9, 0.9};
};
// The frame's 1-pixel outline.
void draw_frame(cairo_t* cr, const Frame& f, const Rgb& ink);
// Tick labels centred below the frame (x) and right-aligned left of it (y), with marks and grid
// lines as the style says.
void draw_ticks(cairo_t* cr, const Frame& f, const std::vector<Tick>& x, const std::vector<Tick>& y,
                const AxisStyle& style);

}  // namespace usc
