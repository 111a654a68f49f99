// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/view_camera.h"

namespace fragsim {

Vec2 frame_to_world(const ViewTransform& t, double px, double py) {
  return Vec2((px - t.origin_x) / t.scale, (t.origin_y - py) / t.scale);
}

void ViewCamera::fit_initial(const Snapshot& snapshot) {
  rect_ = with_plate(model_bounds(*snapshot.model, 0.1), snapshot);
  initial_width_ = rect_.x1 - rect_.x0;
}

void ViewCamera::fit_current(const Snapshot& snapshot) {
  rect_ = with_plate(union_of(model_bounds(*snapshot.model, 0.05), robust_bounds(snapshot, 0.98, 0.05)), snapshot);
}

ViewTransform ViewCamera::transform(const Snapshot& snapshot, DrawOptions options, int width, int height) const {
  options.view = rect_;
  return view_transform(snapshot, options, width, height);
}

void ViewCamera::zoom(const ViewTransform& t, double px, double py, double factor) {
  if (rect_.empty() || !(factor > 0) || !(t.scale > 0)) return;
  // view_transform centres the rectangle and scales it to fit: scaling the rectangle by 1/factor
  // about w scales the picture by factor about w's pixel.
  const Vec2 w = frame_to_world(t, px, py);
  const double f = 1.0 / factor;
  rect_ = ViewRect{w.x() + (rect_.x0 - w.x()) * f, w.y() + (rect_.y0 - w.y()) * f, w.x() + (rect_.x1 - w.x()) * f,
                   w.y() + (rect_.y1 - w.y()) * f};
}

void ViewCamera::pan(const ViewTransform& t, double dx, double dy) {
  if (rect_.empty() || !(t.scale > 0)) return;
  const double sx = -dx / t.scale, sy = dy / t.scale;
  rect_ = ViewRect{rect_.x0 + sx, rect_.y0 + sy, rect_.x1 + sx, rect_.y1 + sy};
}

double ViewCamera::zoom_factor() const {
  const double w = rect_.x1 - rect_.x0;
  return initial_width_ > 0 && w > 0 ? initial_width_ / w : 1.0;
}

}  // namespace fragsim
