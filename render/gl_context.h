// An off-screen OpenGL context from OSMesa (software rendering, no display, no GPU).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tiltwing {

/// Failure of the OpenGL layer (OSMesa or MuJoCo's renderer); the message names which.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Options of the OSMesa context. MuJoCo renders into its own framebuffer object, so the
/// window buffer only has to exist; its size does not limit the render size.
struct GlContextOptions {
  int width = 64;         // window buffer width [px]
  int height = 64;        // window buffer height [px]
  int depth_bits = 24;    // depth buffer of the window buffer
  int stencil_bits = 8;   // stencil buffer of the window buffer
};

/// An OSMesa RGBA context, made current on the constructing thread for its lifetime.
/// Contexts nest: destroying one makes the previously current one current again, so destroy
/// them in reverse order of creation (as scopes do).
class GlContext {
 public:
  /// Creates the context and makes it current; throws GlError naming OSMesa on failure.
  explicit GlContext(const GlContextOptions& options = {});
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;
  /// GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
  std::string version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiltwing
