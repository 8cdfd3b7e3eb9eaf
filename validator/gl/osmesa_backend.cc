// OSMesa backend: Mesa's off-screen GL (llvmpipe), no display server or EGL needed.
//
// This file deliberately does not include glad: osmesa.h brings in <GL/gl.h>, and GL calls go
// through GlBackend's table loaded with OSMesaGetProcAddress.
#include <GL/osmesa.h>

#include <memory>
#include <string>
#include <utility>

#include "gl/factories.h"
#include "gl/gl_backend.h"

namespace fiatlux::gl {
namespace {

class OSMesaBackend final : public GlBackend {
 public:
  explicit OSMesaBackend(OSMesaContext context) : context_(context) {}
  ~OSMesaBackend() override {
    shutdown_gl();
    OSMesaDestroyContext(context_);
  }

  Status start() {
    RendererInfo base;
    base.backend = "osmesa";
    return init_gl(std::move(base), "OSMesa", OSMesaGetProcAddress);
  }

 protected:
  Status make_current() override {
    // OSMesa needs a colour buffer to make a context current. We never draw to it (draws go to
    // framebuffer objects), so one pixel is enough.
    if (OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1)) return ok_status();
    return make_error(ErrorKind::Unavailable, "OSMesa: OSMesaMakeCurrent failed");
  }
  void release_current() override {
    // A NULL context and buffer release the current context (Mesa's osmesa.c).
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }

 private:
  OSMesaContext context_;
  alignas(4) unsigned char buffer_[4] = {0, 0, 0, 0};
};

}  // namespace

Expected<std::unique_ptr<RenderBackend>> create_osmesa() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context == nullptr) {
    return make_error(ErrorKind::Unavailable,
                      "OSMesa: OSMesaCreateContextAttribs failed for an OpenGL 3.3 core context");
  }
  auto backend = std::make_unique<OSMesaBackend>(context);
  Status s = backend->start();
  if (!s) return s.error();
  return std::unique_ptr<RenderBackend>(std::move(backend));
}

}  // namespace fiatlux::gl
