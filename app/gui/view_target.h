// The solid's picture as a texture: a multisampled colour renderbuffer (antialiased edges)
// resolved into a texture that ImGui draws as an image. Redrawn only when something changed, so
// the UI's frame rate does not depend on the size of the solid. Needs a current GL context.
// (render/gl_framebuffer.h resolves into a renderbuffer, which ImGui cannot sample.)
#pragma once

#include <cstdint>
#include <vector>

#include "render/gl.h"

namespace fragsim {

class ViewTarget {
 public:
  ViewTarget() = default;
  ~ViewTarget();
  ViewTarget(const ViewTarget&) = delete;
  ViewTarget& operator=(const ViewTarget&) = delete;

  // (Re)creates the target when the size or sample count differ; samples <= 1: none. Throws
  // std::runtime_error if the framebuffer is incomplete.
  void resize(int width, int height, int samples);
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  bool valid() const { return resolve_fbo_ != 0; }

  void bind();      // for drawing, with the viewport set
  void resolve();   // multisampled -> texture; leaves the default framebuffer bound
  GLuint texture() const { return texture_; }
  // The resolved texture's pixels, RGB, rows in GL order (bottom first).
  void read_rgb(std::vector<uint8_t>* rgb);

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint draw_fbo_ = 0, draw_colour_ = 0, resolve_fbo_ = 0, texture_ = 0;
};

}  // namespace fragsim
