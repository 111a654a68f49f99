// The picture of the solid in the app: render/'s build_frame + GlRenderer into a ViewTarget
// texture, redrawn only when the snapshot, the drawing options, the size or the camera changed,
// and the camera (zoom about a point, pan, fit) in world coordinates. Needs a current GL context.
#pragma once

#include <memory>

#include "app/gui/view_target.h"
#include "render/frame_geometry.h"
#include "sim/snapshot.h"

namespace fragsim {

class FontAtlas;
class GlRenderer;

class SolidView {
 public:
  SolidView();  // compiles the renderer's shader; throws std::runtime_error on GL failure
  ~SolidView();
  SolidView(const SolidView&) = delete;
  SolidView& operator=(const SolidView&) = delete;

  // Redraws into the texture if anything changed since the last draw. `options.view` is ignored:
  // the camera decides what is shown. Returns true if it drew.
  bool update(const std::shared_ptr<const Snapshot>& snapshot, const DrawOptions& options, int width, int height,
              int samples);
  GLuint texture() const { return target_.texture(); }
  ViewTarget& target() { return target_; }
  int width() const { return target_.width(); }
  int height() const { return target_.height(); }
  // The snapshot and transform of the last drawn frame (null / identity before the first).
  const std::shared_ptr<const Snapshot>& drawn() const { return drawn_; }
  const ViewTransform& transform() const { return frame_view_; }
  double speed_scale() const { return speed_scale_; }  // cm/s, of the last frame in speed mode

  // Frame pixels (y down) <-> world (cm, y up), with the last drawn frame's transform.
  Vec2 to_world(double px, double py) const;
  // Zooms by `factor` (> 1: closer) keeping the world point under (px, py) in place.
  void zoom(double px, double py, double factor);
  void pan(double dx, double dy);  // px
  // The whole solid as it was built (grown by 10 %), or everything but the farthest 1 % now.
  void fit_initial(const Model& model);
  void fit_current(const Snapshot& snapshot);
  bool has_camera() const { return !camera_.empty(); }
  double zoom_factor() const;  // magnification relative to fit_initial's

  double last_draw_seconds() const { return last_draw_seconds_; }  // CPU time of the last redraw
  long draws() const { return draws_; }

 private:
  std::unique_ptr<GlRenderer> renderer_;
  std::unique_ptr<FontAtlas> font_;
  ViewTarget target_;
  ViewRect camera_;                // cm, what DrawOptions::view gets
  double initial_extent_ = 0;      // cm, width of the camera after fit_initial
  bool camera_changed_ = true;
  std::shared_ptr<const Snapshot> drawn_;
  DrawOptions drawn_options_;
  ViewTransform frame_view_;
  double speed_scale_ = 0;
  double last_draw_seconds_ = 0;
  long draws_ = 0;
};

}  // namespace fragsim
