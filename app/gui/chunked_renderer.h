// Draws a BuiltFrame into the view's texture a slice per UI frame. Mesa's software rasteriser
// (llvmpipe) rasterises one scene at a time for all contexts of a process, and a 10^4-polygon
// frame is ~150 ms of it: drawn whole, or on another thread's context, it would stall a UI frame
// that long. Here each UI frame draws at most `budget` vertices into the back target and
// flushes; the finished picture becomes the front one, which the UI shows meanwhile.
//
// Why not render/'s GlRenderer: its draw() clears the target and draws a whole frame in one go.
// This class uses the same vertex layout and the same shader logic, and draws vertex ranges.
// UI thread only; needs the UI's GL context for its whole life.
#pragma once

#include <cstddef>
#include <memory>

#include "app/gui/frame_builder.h"
#include "app/gui/view_target.h"
#include "render/gl.h"

namespace fragsim {

class ChunkedRenderer {
 public:
  ChunkedRenderer();  // compiles the shader; throws std::runtime_error with the GL log
  ~ChunkedRenderer();
  ChunkedRenderer(const ChunkedRenderer&) = delete;
  ChunkedRenderer& operator=(const ChunkedRenderer&) = delete;

  // Starts `frame` in the back target (dropping a frame in progress): uploads its vertices and
  // clears the target. samples: multisampling (<= 1: none).
  void begin(std::shared_ptr<const BuiltFrame> frame, int samples);
  // Draws up to `budget` more vertices and waits for them (glFinish: a software rasteriser works
  // at the flush, and the wait makes seconds() its true cost). The multisample resolve is a step
  // of its own. Returns true when the frame is done: it is then the front.
  bool advance(size_t budget);
  double last_seconds() const { return last_seconds_; }  // s, of the last advance()
  size_t last_vertices() const { return last_vertices_; }
  bool busy() const { return drawing_ != nullptr; }
  const std::shared_ptr<const BuiltFrame>& drawing() const { return drawing_; }

  // The last finished picture (null before the first): GL rows bottom up.
  const std::shared_ptr<const BuiltFrame>& front() const { return front_frame_; }
  ViewTarget& front_target() { return *front_; }

 private:
  void upload_font(const FontAtlas& font);

  GLuint program_ = 0, vertex_array_ = 0, buffer_ = 0, atlas_ = 0;
  GLint viewport_location_ = -1, textured_location_ = -1, atlas_location_ = -1;
  const FontAtlas* atlas_font_ = nullptr;
  unsigned long atlas_generation_ = 0;
  std::unique_ptr<ViewTarget> front_, back_;
  std::shared_ptr<const BuiltFrame> front_frame_, drawing_;
  size_t next_ = 0;  // vertices of drawing_ done (shapes, then text)
  double last_seconds_ = 0;
  size_t last_vertices_ = 0;
};

}  // namespace fragsim
