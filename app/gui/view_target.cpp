#include "app/gui/view_target.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fragsim {
namespace {

void check_complete(int width, int height) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("view framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                             " is incomplete (status " + std::to_string(status) + ")");
}

}  // namespace

ViewTarget::~ViewTarget() { release(); }

void ViewTarget::release() {
  if (draw_fbo_) {
    glDeleteFramebuffers(1, &draw_fbo_);
    glDeleteRenderbuffers(1, &draw_colour_);
  }
  if (resolve_fbo_) {
    glDeleteFramebuffers(1, &resolve_fbo_);
    glDeleteTextures(1, &texture_);
  }
  draw_fbo_ = draw_colour_ = resolve_fbo_ = texture_ = 0;
}

void ViewTarget::resize(int width, int height, int samples) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = samples > 1 ? std::min(samples, static_cast<int>(max_samples)) : 0;
  if (valid() && width == width_ && height == height_ && samples == samples_) return;
  release();
  width_ = width;
  height_ = height;
  samples_ = samples;

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  // BGRA: the layout of an X11 window's framebuffer, so that blitting the view into the window
  // can be a plain copy in a software rasteriser.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // drawn 1:1
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  check_complete(width, height);

  if (samples_ > 1) {
    glGenFramebuffers(1, &draw_fbo_);
    glGenRenderbuffers(1, &draw_colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, draw_colour_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_colour_);
    check_complete(width, height);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("view framebuffer");
}

void ViewTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_ ? draw_fbo_ : resolve_fbo_);
  glViewport(0, 0, width_, height_);
}

void ViewTarget::resolve() {
  if (draw_fbo_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ViewTarget::read_rgb(std::vector<uint8_t>* rgb) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  rgb->resize(static_cast<size_t>(width_) * height_ * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rgb->data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("read back the view");
}

}  // namespace fragsim
