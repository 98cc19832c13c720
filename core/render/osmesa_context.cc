#include "core/render/osmesa_context.h"

#include <GL/osmesa.h>

namespace acrl {
namespace {

template <typename Fn>
void resolve(Fn& fn, const char* name) {
  // OSMESAproc is void(*)(), the generic function pointer type, so this cast is well-defined
  // once the pointer is used with the real signature.
  fn = reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
  if (!fn) throw OsMesaError(std::string("OSMesaGetProcAddress: no entry point ") + name);
}

void resolveAll(GlApi& gl) {
  resolve(gl.getString, "glGetString");
  resolve(gl.getError, "glGetError");
  resolve(gl.viewport, "glViewport");
  resolve(gl.clearColor, "glClearColor");
  resolve(gl.clearDepth, "glClearDepth");
  resolve(gl.clearStencil, "glClearStencil");
  resolve(gl.clear, "glClear");
  resolve(gl.enable, "glEnable");
  resolve(gl.disable, "glDisable");
  resolve(gl.matrixMode, "glMatrixMode");
  resolve(gl.loadIdentity, "glLoadIdentity");
  resolve(gl.loadMatrixd, "glLoadMatrixd");
  resolve(gl.multMatrixd, "glMultMatrixd");
  resolve(gl.pushMatrix, "glPushMatrix");
  resolve(gl.popMatrix, "glPopMatrix");
  resolve(gl.ortho, "glOrtho");
  resolve(gl.scaled, "glScaled");
  resolve(gl.lightfv, "glLightfv");
  resolve(gl.lightModelfv, "glLightModelfv");
  resolve(gl.lightModeli, "glLightModeli");
  resolve(gl.materialfv, "glMaterialfv");
  resolve(gl.materialf, "glMaterialf");
  resolve(gl.colorMaterial, "glColorMaterial");
  resolve(gl.color4f, "glColor4f");
  resolve(gl.shadeModel, "glShadeModel");
  resolve(gl.frontFace, "glFrontFace");
  resolve(gl.cullFace, "glCullFace");
  resolve(gl.depthMask, "glDepthMask");
  resolve(gl.depthFunc, "glDepthFunc");
  resolve(gl.blendFunc, "glBlendFunc");
  resolve(gl.blendFuncSeparate, "glBlendFuncSeparate");
  resolve(gl.stencilFunc, "glStencilFunc");
  resolve(gl.stencilOp, "glStencilOp");
  resolve(gl.stencilMask, "glStencilMask");
  resolve(gl.enableClientState, "glEnableClientState");
  resolve(gl.disableClientState, "glDisableClientState");
  resolve(gl.vertexPointer, "glVertexPointer");
  resolve(gl.normalPointer, "glNormalPointer");
  resolve(gl.drawArrays, "glDrawArrays");
  resolve(gl.drawElements, "glDrawElements");
  resolve(gl.finish, "glFinish");
}

std::string glString(const GlApi& gl, GLenum name) {
  const GLubyte* s = gl.getString(name);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

}  // namespace

OsMesaContext::OsMesaContext(int width, int height) : m_width(width), m_height(height) {
  if (width <= 0 || height <= 0)
    throw OsMesaError("OsMesaContext: size must be positive, got " + std::to_string(width) + "x" +
                      std::to_string(height));
  m_pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  m_context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!m_context) throw OsMesaError("OSMesaCreateContextExt(RGBA, depth 24, stencil 8) failed");
  try {
    makeCurrent();
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as images are stored
    resolveAll(m_gl);
    m_renderer = glString(m_gl, GL_RENDERER);
    m_version = glString(m_gl, GL_VERSION);
    if (m_renderer.empty())
      throw OsMesaError(
          "OSMesa context is current but glGetString(GL_RENDERER) is NULL: GL calls are not "
          "reaching it");
  } catch (...) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(m_context);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  if (OSMesaGetCurrentContext() == m_context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(m_context);
}

void OsMesaContext::makeCurrent() {
  if (OSMesaGetCurrentContext() == m_context) return;
  if (!OSMesaMakeCurrent(m_context, m_pixels.data(), GL_UNSIGNED_BYTE, m_width, m_height))
    throw OsMesaError("OSMesaMakeCurrent failed for a " + std::to_string(m_width) + "x" +
                      std::to_string(m_height) + " RGBA8 buffer");
}

void OsMesaContext::finish() { m_gl.finish(); }

}  // namespace acrl
