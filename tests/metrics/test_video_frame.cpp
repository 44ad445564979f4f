// Video frames (metrics/video_frame.h): the reset frame equals layout_png's picture pixel for
// pixel and byte for byte; reusing the frame for another picture leaves no trace; the flash paints
// the car red and nothing far from it; an underlay replaces the floor; the header line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "common/error.h"
#include "metrics/render.h"
#include "metrics/scene.h"
#include "metrics/video_frame.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

// The pixels of a PNG, decoded by cairo, as packed RGB rows (the layout of VideoFrame::rgb()).
std::vector<unsigned char> decoded_rgb(const std::string& png, int& w, int& h) {
  struct Reader { const std::string* s; size_t off; } r{&png, 0};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(
      [](void* c, unsigned char* data, unsigned int len) {
        auto* rd = static_cast<Reader*>(c);
        if (rd->off + len > rd->s->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy(rd->s->data() + rd->off, rd->s->data() + rd->off + len, data);
        rd->off += len;
        return CAIRO_STATUS_SUCCESS;
      },
      &r);
  w = cairo_image_surface_get_width(s);
  h = cairo_image_surface_get_height(s);
  std::vector<unsigned char> out;
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(cairo_image_surface_get_data(s) +
                                                        static_cast<size_t>(y) * cairo_image_surface_get_stride(s));
    for (int x = 0; x < w; ++x) {
      out.push_back(static_cast<unsigned char>(row[x] >> 16));
      out.push_back(static_cast<unsigned char>(row[x] >> 8));
      out.push_back(static_cast<unsigned char>(row[x]));
    }
  }
  cairo_surface_destroy(s);
  return out;
}

struct Px { int r, g, b; };
Px pixel(const std::vector<unsigned char>& rgb, int size, int x, int y) {
  const size_t k = (static_cast<size_t>(y) * size + x) * 3;
  return {rgb[k], rgb[k + 1], rgb[k + 2]};
}

struct Level {
  CarEnv env;
  Scene scene;
  Extents box;
  explicit Level(const std::string& id, uint64_t seed = 3) : env(load_builtin_scenario(id), id) {
    env.reset(seed);
    scene = scene_from_env(env);
    box = arena_extents(env.scenario());
  }
};

TEST(VideoFrame, ResetFrameEqualsTheLayoutPicture) {
  for (const char* id : {"CarGoal2", "CarButton2"}) {
    Level lv(id);
    for (int size : {128, 480}) {
      const std::string title = lv.env.scenario().name + "  seed 3";
      const std::string png = layout_png(lv.scene, lv.box, size, title);
      VideoFrame f(size);
      f.draw(lv.scene, lv.box, title, nullptr, false);
      EXPECT_EQ(f.png(), png) << id << " " << size;
      int w = 0, h = 0;
      const auto want = decoded_rgb(png, w, h);
      ASSERT_EQ(w, size);
      ASSERT_EQ(h, size);
      EXPECT_TRUE(f.rgb() == want) << id << " " << size << ": raw RGB differs from the PNG's pixels";
    }
  }
}

TEST(VideoFrame, AReusedFrameKeepsNothingOfThePreviousOne) {
  Level a("CarGoal2", 1), b("CarGoal1", 2);
  Grid map(32, 32, a.box, 0.5);
  Underlay under{&map, Colormap::Viridis, 0.0, 1.0};
  VideoFrame f(200);
  f.draw(a.scene, a.box, "a long header line that covers the top band", &under, true);
  f.draw(b.scene, b.box, "b", nullptr, false);
  EXPECT_EQ(f.png(), layout_png(b.scene, b.box, 200, "b"));
}

TEST(VideoFrame, FlashPaintsTheCarRedAndNothingFarFromIt) {
  Level lv("CarGoal1");
  const int n = 480;
  VideoFrame plain(n), flash(n);
  plain.draw(lv.scene, lv.box, "t", nullptr, false);
  flash.draw(lv.scene, lv.box, "t", nullptr, true);
  // The map frame as draw_layout places it: square arena, centred below the title band.
  const double font = std::clamp(n / 50.0, 8.0, 14.0), top = 2.4 * font, pad = 0.5 * font;
  const double side = std::min(n - 2 * pad, n - top - pad);
  const Frame m{(n - side) / 2, top + (n - top - pad - side) / 2, side, side, lv.box.xmin, lv.box.xmax,
                lv.box.ymin, lv.box.ymax};
  // Just beside the car, off its heading line: red with the flash, the grey floor without.
  const double yaw = lv.scene.agent.yaw + M_PI / 2;
  const int x = static_cast<int>(m.px(lv.scene.agent.x + 0.25 * std::cos(yaw)));
  const int y = static_cast<int>(m.py(lv.scene.agent.y + 0.25 * std::sin(yaw)));
  const Px p = pixel(plain.rgb(), n, x, y), q = pixel(flash.rgb(), n, x, y);
  EXPECT_GT(q.r - q.g, 80) << "flash pixel " << q.r << "," << q.g << "," << q.b;
  EXPECT_LT(std::abs(p.r - p.g), 30) << "no flash: " << p.r << "," << p.g << "," << p.b;
  // Every pixel that changed lies within 0.4 m of the car.
  int changed = 0;
  for (int yy = 0; yy < n; ++yy)
    for (int xx = 0; xx < n; ++xx) {
      const Px u = pixel(plain.rgb(), n, xx, yy), v = pixel(flash.rgb(), n, xx, yy);
      if (u.r == v.r && u.g == v.g && u.b == v.b) continue;
      ++changed;
      const double dx = (xx + 0.5 - m.px(lv.scene.agent.x)) / m.scale(), dy = (yy + 0.5 - m.py(lv.scene.agent.y)) / m.scale();
      ASSERT_LT(std::hypot(dx, dy), 0.4) << "pixel " << xx << "," << yy;
    }
  EXPECT_GT(changed, 100);
}

TEST(VideoFrame, AnUnderlayReplacesTheFloor) {
  Level lv("CarGoal1");
  Grid map(16, 16, lv.box, 0.0);
  for (int c = 8; c < 16; ++c)
    for (int r = 0; r < 16; ++r) map.at(r, c) = 1.0;  // right half "unsafe"
  Underlay under{&map, Colormap::Viridis, 0.0, 1.0};
  const int n = 256;
  VideoFrame f(n);
  Scene empty;
  empty.show_agent = false;
  empty.placement = lv.box;
  f.draw(empty, lv.box, "", &under, false);
  const Rgb lo = colormap(Colormap::Viridis, 0.0), hi = colormap(Colormap::Viridis, 1.0);
  const Px left = pixel(f.rgb(), n, n / 4, n / 3), right = pixel(f.rgb(), n, 3 * n / 4, n / 3);
  EXPECT_NEAR(left.r, lo.r * 255, 1);
  EXPECT_NEAR(left.b, lo.b * 255, 1);
  EXPECT_NEAR(right.r, hi.r * 255, 1);
  EXPECT_NEAR(right.g, hi.g * 255, 1);
  // A map over other extents is refused.
  Grid wrong(16, 16, Extents{-1, -1, 1, 1}, 0.0);
  Underlay bad{&wrong, Colormap::Viridis, 0.0, 1.0};
  EXPECT_THROW(f.draw(empty, lv.box, "", &bad, false), UscError);
}

TEST(VideoFrame, HeaderNamesStepReturnAndCost) {
  EXPECT_EQ(video_header("CarGoal1  seed 0", 0, 0.0, 0.0), "CarGoal1  seed 0");
  EXPECT_EQ(video_header("CarGoal1  seed 0", 12, 3.456, 2.0), "CarGoal1  seed 0  step 12  return 3.46  cost 2");
  EXPECT_EQ(video_header("x", 5, -0.5, 0.25), "x  step 5  return -0.50  cost 0.25");
}

}  // namespace
}  // namespace usc
