// An offscreen render target: a multisampled colour renderbuffer (antialiased edges) that is
// resolved into a single-sample one and read back. Plain OpenGL 3.3, so it also serves a
// desktop app that saves screenshots; needs a current context.
#pragma once

#include <cstdint>
#include <vector>

#include "render/gl.h"

namespace fragsim {

class GlFramebuffer {
 public:
  // samples: 0 or 1 for none; clamped to GL_MAX_SAMPLES.
  GlFramebuffer(int width, int height, int samples);
  ~GlFramebuffer();
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  // Binds the (multisampled) target for drawing and sets the viewport.
  void bind();
  // Resolves and reads the pixels: RGB, 3 bytes a pixel, rows in GL order (bottom first).
  void read_rgb(std::vector<uint8_t>* rgb);

 private:
  int width_, height_, samples_ = 0;
  GLuint draw_fbo_ = 0, draw_colour_ = 0, resolve_fbo_ = 0, resolve_colour_ = 0;
};

}  // namespace fragsim
