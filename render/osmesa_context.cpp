#include "render/osmesa_context.h"

#include <stdexcept>

#include "render/gl.h"

#include <GL/osmesa.h>

namespace fragsim {
namespace {
constexpr int kDefaultSide = 16;  // px; frames are drawn into framebuffer objects of any size
}

OsmesaContext::OsmesaContext() {
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                            0,                    OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS,    0,                   OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context (is Mesa's libOSMesa llvmpipe?)");
  buffer_.assign(kDefaultSide * kDefaultSide * 4, 0);
  make_current();
  description_ = gl_description();
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, kDefaultSide,
                         kDefaultSide))
    throw std::runtime_error("OSMesa: cannot make the context current");
}

}  // namespace fragsim
