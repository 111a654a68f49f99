// SPDX-License-Identifier: GPL-3.0-or-later
// The plate in rendered frames (render/frame_geometry.h): the snapshot carries the World's plate,
// the fitted view holds a band of it under the solid, and the frame has the plate's grey below
// its surface line and nowhere above it. GL through OSMesa, as test_render_offscreen.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "app/lib/config.h"
#include "render/offscreen_renderer.h"
#include "sim/scene.h"
#include "test_render_fixtures.h"

namespace fragsim {
namespace {

bool same(const uint8_t* p, Rgba c) { return p[0] == c.r && p[1] == c.g && p[2] == c.b; }

// Pixels of colour c in rows [y0, y1) and columns [x0, x1), clamped to the image.
int count_colour(const Image& image, Rgba c, int x0, int x1, int y0, int y1) {
  int count = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) count += same(image.pixel(x, y), c);
  return count;
}

TEST(RenderPlate, WithPlateAddsABandBelowTheSurfaceOnly) {
  auto s = testing::resting_snapshot(testing::square_row_model(2), 0.5, 0.0);
  const ViewRect view{0, 0, 2, 1};
  const ViewRect none = with_plate(view, *s);  // no plate: unchanged
  EXPECT_EQ(none.x0, 0);
  EXPECT_EQ(none.y0, 0);
  EXPECT_EQ(none.x1, 2);
  EXPECT_EQ(none.y1, 1);
  // A horizontal plate 3 cm under the squares (a solid rebounding): the view reaches down to the
  // surface (y = -3) and kPlateBandFraction of the view's larger side (2 cm) below it.
  s->plate = Plate{Vec2(0.3, -3.0), Vec2(0, 1)};
  const ViewRect r = with_plate(view, *s);
  EXPECT_DOUBLE_EQ(r.y0, -3.0 - kPlateBandFraction * 2.0);
  EXPECT_EQ(r.x0, 0);  // the foot of the centre (1, -3) lies within x [0, 2]
  EXPECT_EQ(r.x1, 2);
  EXPECT_EQ(r.y1, 1);
}

// The plate scene (assets/scenes/plate.toml) at t = 0, drawn as `fragsim render plate` draws its
// first frame (the initial view): the surface through the disc's lowest vertex, the plate's grey
// in every pixel of the view below it (3 px off the line) and in none above it.
TEST(RenderPlate, PlateSceneFrameHasThePlateBelowItsSurfaceOnly) {
  const Config config = load_config(resolve_scene_path("plate"), {});
  Scene scene = build_scene(config.scene);
  const std::shared_ptr<const Snapshot> s = make_snapshot(*scene.world);
  ASSERT_TRUE(s->plate.has_value());
  const Model& m = *s->model;
  double lowest = 1e300;  // cm, the lowest vertex (sim/scene.cpp puts the surface through it)
  for (int k = 0; k < m.polygon_count; ++k)
    for (int v = m.vertex_begin[k]; v < m.vertex_begin[k] + m.vertex_count(k); ++v)
      lowest = std::min(lowest, s->y[k] + m.local_vertices[v].y());  // phi = 0 at t = 0
  EXPECT_NEAR(s->plate->point.y(), lowest, 1e-12);
  EXPECT_EQ(s->plate->normal.y(), 1.0);

  DrawOptions o;
  o.mode = ColourMode::kRatio;
  o.view = with_plate(model_bounds(m, 0.06), *s);
  const ViewRect solid = model_bounds(m, 0.06);
  // The band: 8 % of the 40 cm disc's box (+ 6 % each side), deeper than the 6 % margin.
  EXPECT_NEAR(o.view.y0, lowest - kPlateBandFraction * (solid.x1 - solid.x0), 1e-9);
  EXPECT_LT(o.view.y0, solid.y0);

  OffscreenRenderer renderer(400, 400);
  Image image;
  const FrameGeometry g = renderer.render(*s, o, &image);
  const ViewTransform& t = g.view;
  const int x0 = static_cast<int>(std::ceil(t.x(o.view.x0))), x1 = static_cast<int>(std::floor(t.x(o.view.x1)));
  const int top = static_cast<int>(std::ceil(t.y(o.view.y1)));
  const int bottom = static_cast<int>(std::floor(t.y(o.view.y0)));
  const int surface = static_cast<int>(std::lround(t.y(s->plate->point.y())));
  ASSERT_GT(bottom - surface, 10);  // px: a band of the plate to look at
  const int below = count_colour(image, kPlateGrey, x0, x1, surface + 3, bottom);
  EXPECT_EQ(below, (x1 - x0) * (bottom - surface - 3)) << "plate grey in every pixel below the surface";
  EXPECT_EQ(count_colour(image, kPlateGrey, 0, image.width, 0, surface - 2), 0) << "no plate grey above it";
  // The surface line, left of the disc (x at the view's left edge + 2 px).
  EXPECT_GT(count_colour(image, kPlateLine, x0 + 2, x0 + 3, surface - 2, surface + 3), 0);
  // None in the view above it (the time's anti-aliased text above the view has a few such greys).
  EXPECT_EQ(count_colour(image, kPlateLine, x0, x1, top, surface - 3), 0);
}

// A tilted plate under two squares: grey below the line (world points at height -0.3 cm), the
// background above it, and no plate without one.
TEST(RenderPlate, TiltedPlate) {
  auto s = testing::resting_snapshot(testing::square_row_model(2), 0.5, 0.0);
  DrawOptions o;
  o.mode = ColourMode::kPlain;
  o.show_time = o.show_colour_bar = o.show_scale_bar = false;
  o.view = ViewRect{-1.0, -1.5, 3.0, 1.5};
  OffscreenRenderer renderer(240, 180);
  Image image;
  FrameGeometry g = renderer.render(*s, o, &image);
  EXPECT_EQ(count_colour(image, kPlateGrey, 0, image.width, 0, image.height), 0) << "no plate";

  const Vec2 normal = Vec2(-1, 4).normalized();
  s->plate = Plate{Vec2(1.0, -0.2), normal};
  g = renderer.render(*s, o, &image);
  const auto at = [&](const Vec2& w) {
    return image.pixel(static_cast<int>(std::floor(g.view.x(w.x()))), static_cast<int>(std::floor(g.view.y(w.y()))));
  };
  const Vec2 along(normal.y(), -normal.x());
  for (double u : {-1.5, 0.0, 1.5}) {
    const Vec2 on = s->plate->point + u * along;
    EXPECT_TRUE(same(at(on - 0.3 * normal), kPlateGrey)) << "below the surface at u = " << u;
    // Between the line and the squares: the background.
    EXPECT_TRUE(same(at(on + 0.15 * normal), Rgba{255, 255, 255, 255})) << "above the surface at u = " << u;
  }
  EXPECT_TRUE(same(at(Vec2(-0.9, 1.4)), Rgba{255, 255, 255, 255})) << "background, top left";
}

// A view wider than the frame's shape (the shattered disc spread along the plate) leaves room
// above and below it: the band ends at the view's bottom (y = -0.5 cm) instead of filling the
// frame's lower part.
TEST(RenderPlate, BandEndsAtTheViewsBottom) {
  auto s = testing::resting_snapshot(testing::square_row_model(2), 0.5, 0.0);
  s->plate = Plate{Vec2(0, 0), Vec2(0, 1)};
  DrawOptions o;
  o.mode = ColourMode::kPlain;
  o.show_time = o.show_colour_bar = o.show_scale_bar = false;
  o.view = ViewRect{-1.0, -0.5, 3.0, 1.0};  // 4 x 1.5 cm in a square frame
  OffscreenRenderer renderer(200, 200);
  Image image;
  const FrameGeometry g = renderer.render(*s, o, &image);
  const int surface = static_cast<int>(std::lround(g.view.y(0.0)));
  const int bottom = static_cast<int>(std::lround(g.view.y(-0.5)));
  ASSERT_GT(image.height - bottom, 20);  // px of frame below the view
  const int x0 = static_cast<int>(std::ceil(g.view.x(-1.0))), x1 = static_cast<int>(std::floor(g.view.x(3.0)));
  EXPECT_EQ(count_colour(image, kPlateGrey, x0, x1, surface + 3, bottom - 1), (x1 - x0) * (bottom - 1 - surface - 3));
  EXPECT_EQ(count_colour(image, kPlateGrey, 0, image.width, bottom + 2, image.height), 0);
}

}  // namespace
}  // namespace fragsim
