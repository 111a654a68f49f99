#include "app/gui/solid_view.h"

#include <chrono>

#include "render/font.h"
#include "render/gl_renderer.h"

namespace fragsim {
namespace {

bool same_options(const DrawOptions& a, const DrawOptions& b) {
  return a.mode == b.mode && a.strain_scale == b.strain_scale && a.speed_scale == b.speed_scale &&
         a.show_time == b.show_time && a.show_colour_bar == b.show_colour_bar && a.show_scale_bar == b.show_scale_bar &&
         a.title == b.title && a.background == b.background && a.beam_width == b.beam_width;
}

}  // namespace

SolidView::SolidView() : renderer_(std::make_unique<GlRenderer>()) {}

SolidView::~SolidView() = default;

bool SolidView::update(const std::shared_ptr<const Snapshot>& snapshot, const DrawOptions& options, int width,
                       int height, int samples) {
  if (!snapshot || width < 16 || height < 16) return false;
  if (camera_.empty()) fit_initial(*snapshot->model);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int resolved_samples = samples > 1 ? std::min(samples, static_cast<int>(max_samples)) : 0;
  const bool resized = width != target_.width() || height != target_.height() || resolved_samples != target_.samples();
  if (!resized && !camera_changed_ && snapshot == drawn_ && same_options(options, drawn_options_)) return false;

  const auto start = std::chrono::steady_clock::now();
  target_.resize(width, height, samples);
  const std::vector<float> sizes = overlay_font_sizes(width, height);
  if (!font_ || font_->pixel_size(0) != sizes[0] || font_->pixel_size(1) != sizes[1]) {
    font_ = std::make_unique<FontAtlas>(default_font_path(), sizes);
    renderer_->set_font(*font_);
  }
  DrawOptions o = options;
  o.view = camera_;
  const FrameGeometry frame = build_frame(*snapshot, o, font_.get(), width, height);
  target_.bind();
  renderer_->draw(frame, /*flip_y=*/true);  // texture rows top first, as ImGui::Image shows them
  target_.resolve();
  frame_view_ = frame.view;
  speed_scale_ = frame.speed_scale;
  drawn_ = snapshot;
  drawn_options_ = options;
  camera_changed_ = false;
  ++draws_;
  last_draw_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

Vec2 SolidView::to_world(double px, double py) const {
  const ViewTransform& t = frame_view_;
  return Vec2((px - t.origin_x) / t.scale, (t.origin_y - py) / t.scale);
}

void SolidView::zoom(double px, double py, double factor) {
  if (camera_.empty() || !(factor > 0)) return;
  const Vec2 w = to_world(px, py);
  const double f = 1.0 / factor;
  camera_ = ViewRect{w.x() + (camera_.x0 - w.x()) * f, w.y() + (camera_.y0 - w.y()) * f, w.x() + (camera_.x1 - w.x()) * f,
                     w.y() + (camera_.y1 - w.y()) * f};
  // The transform of the next frame, so that several zooms in one UI frame compose.
  frame_view_.scale *= factor;
  frame_view_.origin_x = px - (px - frame_view_.origin_x) * factor;
  frame_view_.origin_y = py - (py - frame_view_.origin_y) * factor;
  camera_changed_ = true;
}

void SolidView::pan(double dx, double dy) {
  if (camera_.empty() || !(frame_view_.scale > 0)) return;
  const double sx = -dx / frame_view_.scale, sy = dy / frame_view_.scale;
  camera_ = ViewRect{camera_.x0 + sx, camera_.y0 + sy, camera_.x1 + sx, camera_.y1 + sy};
  frame_view_.origin_x += dx;
  frame_view_.origin_y += dy;
  camera_changed_ = true;
}

void SolidView::fit_initial(const Model& model) {
  camera_ = model_bounds(model, 0.1);
  camera_changed_ = true;
  initial_extent_ = camera_.x1 - camera_.x0;
}

void SolidView::fit_current(const Snapshot& snapshot) {
  camera_ = union_of(model_bounds(*snapshot.model, 0.05), robust_bounds(snapshot, 0.98, 0.05));
  camera_changed_ = true;
}

double SolidView::zoom_factor() const {
  const double w = camera_.x1 - camera_.x0;
  return initial_extent_ > 0 && w > 0 ? initial_extent_ / w : 1.0;
}

}  // namespace fragsim
