#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

struct osmesa_context;

namespace acrl {

/// The OpenGL 1.x/2.x entry points the renderer uses, resolved through the context's own
/// loader (OSMesaGetProcAddress) rather than by the linker: in a process that also loads
/// Qt or glvnd, a plain `glClear` can bind to glvnd's libOpenGL, which knows nothing of an
/// OSMesa context. Another context class (EGL surfaceless) can fill the same table.
struct GlApi {
  decltype(&::glGetString) getString = nullptr;
  decltype(&::glGetError) getError = nullptr;
  decltype(&::glViewport) viewport = nullptr;
  decltype(&::glClearColor) clearColor = nullptr;
  decltype(&::glClearDepth) clearDepth = nullptr;
  decltype(&::glClearStencil) clearStencil = nullptr;
  decltype(&::glClear) clear = nullptr;
  decltype(&::glEnable) enable = nullptr;
  decltype(&::glDisable) disable = nullptr;
  decltype(&::glMatrixMode) matrixMode = nullptr;
  decltype(&::glLoadIdentity) loadIdentity = nullptr;
  decltype(&::glLoadMatrixd) loadMatrixd = nullptr;
  decltype(&::glMultMatrixd) multMatrixd = nullptr;
  decltype(&::glPushMatrix) pushMatrix = nullptr;
  decltype(&::glPopMatrix) popMatrix = nullptr;
  decltype(&::glOrtho) ortho = nullptr;
  decltype(&::glScaled) scaled = nullptr;
  decltype(&::glLightfv) lightfv = nullptr;
  decltype(&::glLightModelfv) lightModelfv = nullptr;
  decltype(&::glLightModeli) lightModeli = nullptr;
  decltype(&::glMaterialfv) materialfv = nullptr;
  decltype(&::glMaterialf) materialf = nullptr;
  decltype(&::glColorMaterial) colorMaterial = nullptr;
  decltype(&::glColor4f) color4f = nullptr;
  decltype(&::glShadeModel) shadeModel = nullptr;
  decltype(&::glFrontFace) frontFace = nullptr;
  decltype(&::glCullFace) cullFace = nullptr;
  decltype(&::glDepthMask) depthMask = nullptr;
  decltype(&::glDepthFunc) depthFunc = nullptr;
  decltype(&::glBlendFunc) blendFunc = nullptr;
  PFNGLBLENDFUNCSEPARATEPROC blendFuncSeparate = nullptr;
  decltype(&::glStencilFunc) stencilFunc = nullptr;
  decltype(&::glStencilOp) stencilOp = nullptr;
  decltype(&::glStencilMask) stencilMask = nullptr;
  decltype(&::glEnableClientState) enableClientState = nullptr;
  decltype(&::glDisableClientState) disableClientState = nullptr;
  decltype(&::glVertexPointer) vertexPointer = nullptr;
  decltype(&::glNormalPointer) normalPointer = nullptr;
  decltype(&::glDrawArrays) drawArrays = nullptr;
  decltype(&::glDrawElements) drawElements = nullptr;
  decltype(&::glFinish) finish = nullptr;
};

/// The offscreen context could not be created or made current; what() says which step failed.
class OsMesaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An offscreen OpenGL context (Mesa's software rasteriser, OSMesa) that draws into its own
/// RGBA8 buffer of width × height pixels, rows top-down, with a 24-bit depth and an 8-bit
/// stencil buffer. It is the only place in the project that creates a GL context.
///
/// Thread contract: a GL context is current on one thread at a time. The constructor makes
/// this context current on the calling thread; create it, use it and destroy it on that one
/// thread. Several contexts may live on one thread: call makeCurrent() before drawing with
/// one (cheap when it is current already). Do not share one context between threads.
class OsMesaContext {
 public:
  /// Creates the context and its buffer and makes it current. Throws OsMesaError if the size
  /// is not positive, if OSMesa cannot create the context or bind it (a size above its maximum
  /// fails here), if an entry point cannot be resolved, or if GL calls do not reach the
  /// context (no renderer string).
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Binds this context and its buffer to the calling thread. Throws OsMesaError on failure.
  void makeCurrent();
  /// Waits for drawing to end, so that pixels() holds the finished frame.
  void finish();

  const GlApi& gl() const { return m_gl; }
  int width() const { return m_width; }
  int height() const { return m_height; }
  /// RGBA8, width*height*4 bytes, row 0 at the top. Complete after finish().
  const std::vector<std::uint8_t>& pixels() const { return m_pixels; }
  /// GL_RENDERER and GL_VERSION, read once at creation (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& renderer() const { return m_renderer; }
  const std::string& version() const { return m_version; }

 private:
  int m_width = 0;
  int m_height = 0;
  std::vector<std::uint8_t> m_pixels;
  osmesa_context* m_context = nullptr;
  GlApi m_gl;
  std::string m_renderer, m_version;
};

}  // namespace acrl
