#include "app/gui/chunked_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace fragsim {
namespace {

// render/gl_renderer.cpp's shader, without its flip (the view is always drawn GL's way up).
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;  // px, y down
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour;
uniform vec2 viewport;                  // px
out vec2 v_uv;
out vec4 v_colour;
void main() {
  gl_Position = vec4(2.0 * position.x / viewport.x - 1.0, 1.0 - 2.0 * position.y / viewport.y, 0.0, 1.0);
  v_uv = uv;
  v_colour = colour;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D atlas;
uniform int textured;
out vec4 fragment;
void main() {
  float coverage = textured != 0 ? texture(atlas, v_uv).r : 1.0;
  fragment = vec4(v_colour.rgb, v_colour.a * coverage);
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("view: shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

ChunkedRenderer::ChunkedRenderer() : front_(std::make_unique<ViewTarget>()), back_(std::make_unique<ViewTarget>()) {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("view: shader does not link: ") + log);
  }
  viewport_location_ = glGetUniformLocation(program_, "viewport");
  textured_location_ = glGetUniformLocation(program_, "textured");
  atlas_location_ = glGetUniformLocation(program_, "atlas");

  glGenVertexArrays(1, &vertex_array_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  for (GLuint a : {0u, 1u, 2u}) glEnableVertexAttribArray(a);
  const GLsizei stride = sizeof(Vertex);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, x)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, u)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<const void*>(offsetof(Vertex, colour)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  glGenTextures(1, &atlas_);
  glBindTexture(GL_TEXTURE_2D, atlas_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const unsigned char empty = 0;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 1, 1, 0, GL_RED, GL_UNSIGNED_BYTE, &empty);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("view renderer setup");
}

ChunkedRenderer::~ChunkedRenderer() {
  glDeleteTextures(1, &atlas_);
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteProgram(program_);
}

void ChunkedRenderer::upload_font(const FontAtlas& font) {
  if (&font == atlas_font_ && font.generation() == atlas_generation_) return;
  glBindTexture(GL_TEXTURE_2D, atlas_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.width(), font.height(), 0, GL_RED, GL_UNSIGNED_BYTE, font.pixels().data());
  glBindTexture(GL_TEXTURE_2D, 0);
  atlas_font_ = &font;
  atlas_generation_ = font.generation();
}

void ChunkedRenderer::begin(std::shared_ptr<const BuiltFrame> frame, int samples) {
  drawing_ = std::move(frame);
  next_ = 0;
  const FrameGeometry& g = drawing_->geometry;
  back_->resize(g.width, g.height, samples);
  if (drawing_->font) upload_font(*drawing_->font);
  // One upload for the whole frame (shapes, then text), into a fresh buffer.
  const size_t shapes = g.shapes.size() * sizeof(Vertex), text = g.text.size() * sizeof(Vertex);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shapes + text), nullptr, GL_STREAM_DRAW);
  if (shapes) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(shapes), g.shapes.data());
  if (text) glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(shapes), static_cast<GLsizeiptr>(text), g.text.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  back_->bind();
  const Rgba b = g.background;
  glClearColor(b.r / 255.0f, b.g / 255.0f, b.b / 255.0f, b.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("view frame upload");
}

bool ChunkedRenderer::advance(size_t budget) {
  if (!drawing_) return false;
  const auto start = std::chrono::steady_clock::now();
  const FrameGeometry& g = drawing_->geometry;
  const size_t shapes = g.shapes.size(), total = shapes + g.text.size();
  last_vertices_ = 0;
  if (next_ < total) {
    back_->bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(program_);
    glUniform2f(viewport_location_, static_cast<float>(g.width), static_cast<float>(g.height));
    glUniform1i(atlas_location_, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlas_);
    glBindVertexArray(vertex_array_);
    // Whole triangles only.
    const size_t end = std::min(total, next_ + std::max<size_t>(3, budget - budget % 3));
    last_vertices_ = end - next_;
    if (next_ < shapes) {
      const size_t stop = std::min(end, shapes);
      glUniform1i(textured_location_, 0);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(next_), static_cast<GLsizei>(stop - next_));
      next_ = stop;
    }
    if (next_ >= shapes && next_ < end) {
      glUniform1i(textured_location_, 1);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(next_), static_cast<GLsizei>(end - next_));
      next_ = end;
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  bool done = false;
  if (next_ >= total && (last_vertices_ == 0 || back_->samples() <= 1)) {
    back_->resolve();
    std::swap(front_, back_);
    front_frame_ = std::move(drawing_);
    drawing_.reset();
    done = true;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glFinish();
  check_gl("view slice");
  last_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return done;
}

}  // namespace fragsim
