#include "render/gl_context.h"

#include <GL/osmesa.h>

namespace tiltwing {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // the window buffer OSMesa draws into (unused by FBO rendering)
  // the context that was current before, restored on destruction so contexts may nest
  OSMesaContext prev = nullptr;
  void* prev_buffer = nullptr;
  GLint prev_w = 0, prev_h = 0;
};

namespace {

std::string glString(GLenum name) {
  // resolve glGetString through OSMesa rather than a libGL that may not be loaded
  using GetString = const GLubyte* (*)(GLenum);
  auto fn = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
  if (!fn) return "unknown";
  const GLubyte* s = fn(name);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace

GlContext::GlContext(const GlContextOptions& o) : impl_(std::make_unique<Impl>()) {
  if (o.width <= 0 || o.height <= 0) {
    throw GlError("OSMesa: window buffer size must be positive, got " + std::to_string(o.width) + "x" +
                  std::to_string(o.height));
  }
  impl_->prev = OSMesaGetCurrentContext();
  if (impl_->prev) {
    GLint format = 0;
    if (!OSMesaGetColorBuffer(impl_->prev, &impl_->prev_w, &impl_->prev_h, &format, &impl_->prev_buffer)) {
      impl_->prev = nullptr;
    }
  }
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, o.depth_bits, o.stencil_bits, 0, nullptr);
  if (!impl_->ctx) {
    throw GlError("OSMesa: OSMesaCreateContextExt failed (RGBA, depth " + std::to_string(o.depth_bits) +
                  ", stencil " + std::to_string(o.stencil_bits) + "); is libosmesa6 installed and working?");
  }
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  const bool too_big = (max_w > 0 && o.width > max_w) || (max_h > 0 && o.height > max_h);
  if (!too_big) impl_->buffer.resize(static_cast<size_t>(o.width) * o.height * 4);
  if (too_big || !OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, o.width, o.height)) {
    OSMesaDestroyContext(impl_->ctx);
    throw GlError("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(o.width) + "x" +
                  std::to_string(o.height) + " buffer (limit " + std::to_string(max_w) + "x" +
                  std::to_string(max_h) + ")");
  }
}

GlContext::~GlContext() {
  OSMesaDestroyContext(impl_->ctx);
  if (impl_->prev) OSMesaMakeCurrent(impl_->prev, impl_->prev_buffer, GL_UNSIGNED_BYTE, impl_->prev_w, impl_->prev_h);
}

std::string GlContext::renderer() const { return glString(GL_RENDERER); }
std::string GlContext::version() const { return glString(GL_VERSION); }

}  // namespace tiltwing
