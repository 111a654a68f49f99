// SPDX-License-Identifier: GPL-3.0-or-later
// The solid view's camera (app/gui/view_camera.h) against render/'s view_transform: a zoom
// keeps the world point under the mouse where it was, a pan moves the picture by the drag.
#include "app/gui/view_camera.h"

#include <gtest/gtest.h>

#include "test_render_fixtures.h"

namespace fragsim {
namespace {

TEST(GuiViewCamera, FitShowsTheWholeSolid) {
  const auto s = testing::resting_snapshot(testing::square_row_model(4), 0.5, 0.0);
  ViewCamera camera;
  EXPECT_TRUE(camera.empty());
  camera.fit_initial(*s);
  const ViewRect r = camera.rect();
  EXPECT_LT(r.x0, 0.0);
  EXPECT_GT(r.x1, 4.0);
  EXPECT_LT(r.y0, 0.0);
  EXPECT_GT(r.y1, 1.0);
  EXPECT_DOUBLE_EQ(camera.zoom_factor(), 1.0);
  const ViewTransform t = camera.transform(*s, DrawOptions{}, 800, 600);
  EXPECT_GT(t.x(4.0), t.x(0.0));
  EXPECT_GE(t.x(0.0), 0.0f);
  EXPECT_LE(t.x(4.0), 800.0f);
}

// With a plate 2 cm under the squares, both fits reach down to its surface and a band of
// kPlateBandFraction of the rectangle's larger side below it (render/frame_geometry.h).
TEST(GuiViewCamera, FitsKeepABandOfThePlate) {
  const auto s = testing::resting_snapshot(testing::square_row_model(4), 0.5, 0.0);
  s->plate = Plate{Vec2(0, -2.0), Vec2(0, 1)};
  ViewCamera camera;
  camera.fit_initial(*s);
  const ViewRect without = model_bounds(*s->model, 0.1);  // fit_initial's rectangle without a plate
  EXPECT_DOUBLE_EQ(camera.rect().y0, -2.0 - kPlateBandFraction * (without.x1 - without.x0));
  EXPECT_DOUBLE_EQ(camera.rect().y1, without.y1);
  camera.fit_current(*s);
  EXPECT_LT(camera.rect().y0, -2.0);
}

TEST(GuiViewCamera, ZoomKeepsThePointUnderTheMouse) {
  const auto s = testing::resting_snapshot(testing::square_row_model(4), 0.5, 0.0);
  ViewCamera camera;
  camera.fit_initial(*s);
  const DrawOptions options;
  const ViewTransform t = camera.transform(*s, options, 800, 600);
  const double px = 250, py = 180;
  const Vec2 w = frame_to_world(t, px, py);
  camera.zoom(t, px, py, 2.5);
  const ViewTransform zoomed = camera.transform(*s, options, 800, 600);
  EXPECT_NEAR(zoomed.scale, 2.5 * t.scale, 1e-9 * t.scale);
  EXPECT_NEAR(zoomed.x(w.x()), px, 1e-3);
  EXPECT_NEAR(zoomed.y(w.y()), py, 1e-3);
  EXPECT_NEAR(camera.zoom_factor(), 2.5, 1e-12);
}

TEST(GuiViewCamera, PanMovesThePictureByTheDrag) {
  const auto s = testing::resting_snapshot(testing::square_row_model(4), 0.5, 0.0);
  ViewCamera camera;
  camera.fit_initial(*s);
  const DrawOptions options;
  const ViewTransform t = camera.transform(*s, options, 800, 600);
  camera.pan(t, 30, -12);
  const ViewTransform moved = camera.transform(*s, options, 800, 600);
  EXPECT_NEAR(moved.x(1.0) - t.x(1.0), 30, 1e-3);
  EXPECT_NEAR(moved.y(0.5) - t.y(0.5), -12, 1e-3);
  EXPECT_NEAR(moved.scale, t.scale, 1e-12);
}

}  // namespace
}  // namespace fragsim
