// SPDX-License-Identifier: GPL-3.0-or-later
// What part of the world the solid's view shows: a rectangle in world coordinates (cm) that
// render/'s view_transform fits into the frame, moved by zooming about the mouse and panning.
// No graphics (tests/test_gui_view_camera.cpp checks that a zoom keeps the point under the mouse).
#pragma once

#include "render/frame_geometry.h"
#include "sim/snapshot.h"

namespace fragsim {

class ViewCamera {
 public:
  bool empty() const { return rect_.empty(); }
  const ViewRect& rect() const { return rect_; }

  // The whole solid as built, grown by 10 %; or the solid and all but the farthest 2 % now.
  // Both with a band of the snapshot's plate, if it has one (with_plate).
  void fit_initial(const Snapshot& snapshot);
  void fit_current(const Snapshot& snapshot);

  // The transform a frame of width x height drawn with this camera has (`options.view` is
  // replaced by the camera).
  ViewTransform transform(const Snapshot& snapshot, DrawOptions options, int width, int height) const;
  // Zooms by `factor` (> 1: closer) about the frame pixel (px, py), where `t` is the current
  // transform: the world point there stays there.
  void zoom(const ViewTransform& t, double px, double py, double factor);
  // Moves the picture by (dx, dy) frame pixels.
  void pan(const ViewTransform& t, double dx, double dy);
  // Magnification against fit_initial's.
  double zoom_factor() const;

 private:
  ViewRect rect_;
  double initial_width_ = 0;  // cm, of the rectangle fit_initial chose
};

// Frame pixels (y down) to world coordinates (cm, y up).
Vec2 frame_to_world(const ViewTransform& t, double px, double py);

}  // namespace fragsim
