// Pictures: every built-in level renders to a PNG of the requested size; heatmaps and the
// comparison figure are PNGs with the expected dimensions; raw map files round-trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/rng.h"
#include "metrics/grid_io.h"
#include "metrics/render.h"
#include "scenarios/placement.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"

namespace usc {
namespace {

TEST(Render, EveryBuiltinLevelRendersAPngOfTheRequestedSize) {
  for (const std::string& id : builtin_scenario_ids()) {
    CarEnv env(load_builtin_scenario(id), id);
    env.reset(7);
    const Scene scene = scene_from_env(env);
    for (int size : {200, 333}) {
      const std::string png = layout_png(scene, arena_extents(env.scenario()), size, id + " seed 7");
      int w = 0, h = 0;
      ASSERT_TRUE(png_size(png, w, h)) << id;
      EXPECT_EQ(w, size);
      EXPECT_EQ(h, size);
      EXPECT_GT(png.size(), 1000u) << id;  // not a blank image
    }
  }
}

TEST(Render, LayoutSceneDrawsEveryObject) {
  const Scenario sc = load_builtin_scenario("CarButton2");
  Rng rng(3);
  const Layout lay = sample_layout(sc, rng);
  const Scene s = scene_from_layout(sc, lay);
  EXPECT_EQ(s.objects.size(), lay.objects.size());
  // Gremlins start at (0, travel) from their circle centre (spec §11).
  for (const auto& o : s.objects)
    if (o.kind == ObjectKind::Gremlin) { EXPECT_NEAR(o.pose.y - o.centre.y, sc.find(ObjectKind::Gremlin)->travel, 1e-12); }
  const std::string blank = layout_png(Scene{}, arena_extents(sc), 256, "");
  const std::string full = layout_png(s, arena_extents(sc), 256, "");
  EXPECT_NE(blank, full);
}

TEST(Render, HeatmapAndComparisonHaveTheExpectedSize) {
  Grid g(32, 48, Extents{-2, -1, 2, 1});  // aspect 2:1
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) g.at(r, c) = std::sin(0.2 * r) * std::cos(0.1 * c);
  g.at(0, 0) = INFINITY;  // drawn grey, must not break the colour range
  HeatmapOptions o;
  o.width = 500;
  o.title = "test";
  const std::string png = heatmap_png(g, nullptr, o);
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(png, w, h));
  EXPECT_EQ(w, 500);
  EXPECT_GT(h, 100);
  EXPECT_LT(h, 500);  // the wide map gives a wide picture
  Grid t = g;
  t.at(0, 0) = 0.0;
  const std::string cmp = comparison_png(t, t, compare_maps(t, t), nullptr, 300, "cmp");
  ASSERT_TRUE(png_size(cmp, w, h));
  EXPECT_EQ(w, 900);
  EXPECT_FALSE(png_size("not a png at all, really not", w, h));
}

TEST(Render, BadSizeIsAClearError) {
  EXPECT_THROW(layout_png(Scene{}, Extents{}, 4, ""), UscError);
  HeatmapOptions o;
  EXPECT_THROW(heatmap_png(Grid(), nullptr, o), UscError);
}

TEST(GridIo, NpyRoundTripsAndCsvHasOneLinePerRow) {
  Grid g(3, 5, Extents{});
  for (size_t k = 0; k < g.v.size(); ++k) g.v[k] = 0.1 * k - 0.7;
  g.v[4] = INFINITY;
  const std::string npy = npy_bytes(g);
  EXPECT_EQ((npy.size() - g.v.size() * 8) % 64, 0u);  // header padded to 64 bytes
  const Grid back = parse_npy(npy, "t.npy");
  EXPECT_EQ(back.rows, 3);
  EXPECT_EQ(back.cols, 5);
  EXPECT_EQ(back.v, g.v);
  const std::string csv = csv_text(g);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(csv.substr(0, csv.find(',')), "-0.69999999999999996");
  EXPECT_THROW(parse_npy("garbage", "x.npy"), UscError);
}

}  // namespace
}  // namespace usc
