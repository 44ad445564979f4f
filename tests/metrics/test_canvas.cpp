// The shared canvas: picture size limits, a white picture as PNG, text placed by its advance,
// the frame's mapping, tick values and labels, and PNG files written atomically.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/canvas.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

// The canvas's pixels, decoded back from its PNG.
struct Pixels {
  explicit Pixels(const std::string& png) {
    struct Reader { const std::string* s; size_t off; } r{&png, 0};
    surf = cairo_image_surface_create_from_png_stream(
        [](void* c, unsigned char* data, unsigned int len) {
          auto* rd = static_cast<Reader*>(c);
          if (rd->off + len > rd->s->size()) return CAIRO_STATUS_READ_ERROR;
          std::copy(rd->s->data() + rd->off, rd->s->data() + rd->off + len, data);
          rd->off += len;
          return CAIRO_STATUS_SUCCESS;
        },
        &r);
  }
  ~Pixels() { cairo_surface_destroy(surf); }
  uint32_t at(int x, int y) const {
    const auto* row = cairo_image_surface_get_data(surf) + static_cast<size_t>(y) * cairo_image_surface_get_stride(surf);
    return reinterpret_cast<const uint32_t*>(row)[x] & 0xffffff;
  }
  cairo_surface_t* surf;
};

TEST(Canvas, SizeLimitsAndAWhitePicture) {
  EXPECT_THROW(Canvas(15, 100), UscError);
  EXPECT_THROW(Canvas(100, 16385), UscError);
  const Canvas c(40, 20);
  const std::string png = c.png();
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(png, w, h));
  EXPECT_EQ(w, 40);
  EXPECT_EQ(h, 20);
  const Pixels p(png);
  EXPECT_EQ(p.at(0, 0), 0xffffffu);
  EXPECT_EQ(p.at(39, 19), 0xffffffu);
  EXPECT_FALSE(png_size("not a png at all, really not", w, h));
}

TEST(Canvas, FrameAndTextPlacement) {
  const Canvas c(200, 100);
  const Frame f{20, 10, 160, 80, -2, 2, 0, 1};
  EXPECT_EQ(f.px(-2), 20.0);
  EXPECT_EQ(f.px(2), 180.0);
  EXPECT_EQ(f.py(1), 10.0);  // y up in the data
  EXPECT_EQ(f.py(0), 90.0);
  EXPECT_EQ(f.scale(), 40.0);
  set_rgb(c.cr(), 0, 0, 0);
  draw_frame(c.cr(), f, {0, 0, 0});
  // Right-aligned text ends at x: all its ink lies left of it.
  draw_text(c.cr(), 100, 60, "MMM", 20, 1.0);
  const Pixels p(c.png());
  EXPECT_NE(p.at(20, 50), 0xffffffu);  // the frame's left edge
  bool ink_left = false, ink_right = false;
  for (int y = 40; y < 62; ++y) {
    for (int x = 60; x < 99; ++x) ink_left |= p.at(x, y) != 0xffffffu;
    for (int x = 102; x < 140; ++x) ink_right |= p.at(x, y) != 0xffffffu;
  }
  EXPECT_TRUE(ink_left);
  EXPECT_FALSE(ink_right);
  EXPECT_GT(text_advance(c.cr(), "MMM", 20), text_advance(c.cr(), "M", 20));
}

TEST(Canvas, Ticks) {
  const auto m = integer_ticks(-2.5, 2.0);
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m.front().at, -2.0);
  EXPECT_EQ(m.front().label, "-2");
  EXPECT_EQ(m.back().label, "2");
  const auto s = step_ticks(0, 50000, 6);  // step 10000: labels in thousands
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[1].label, "10k");
  EXPECT_EQ(s[5].at, 50000.0);
  const auto f = step_ticks(-0.45, 0.05, 6);  // step 0.1, one decimal, no "-0.0"
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f.front().label, "-0.4");
  EXPECT_EQ(f.back().label, "0.0");
  EXPECT_EQ(step_ticks(3, 3, 6).size(), 1u);  // an empty range still gets a tick
}

TEST(Canvas, PngFilesAreAtomicAndErrorsNameThePath) {
  const std::string dir = (fs::temp_directory_path() / ("usc_canvas_" + std::to_string(::getpid()))).string();
  fs::create_directories(dir);
  const Canvas c(32, 32);
  c.save_png(dir + "/a.png");
  EXPECT_EQ(read_file(dir + "/a.png"), c.png());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);  // no temporary left
  try {
    c.save_png(dir + "/missing/b.png");
    FAIL();
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir + "/missing/b.png: cannot write PNG (", 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/missing"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace usc
