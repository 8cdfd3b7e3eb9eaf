// OSMesa backend: Mesa's off-screen GL (llvmpipe), no display server or EGL needed.
//
// This file deliberately does not include glad: osmesa.h brings in <GL/gl.h>, and GL calls go
// through GlBackend's table loaded with OSMesaGetProcAddress.
//
// libOSMesa is opened with dlopen when the first OSMesa backend is made, not linked: it links
// libLLVM, whose loading and static constructors cost every fiatlux process about 17 ms at start
// (measured on a program that only links it: 18.2 ms against 1.3 ms), `fiatlux lint` included,
// which never draws. dlopen finds the same libglapi.so.0 EGL's Mesa driver uses (one copy per
// process, by soname), so the shared dispatch described in gl_backend.h is unchanged.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "gl/internal/factories.h"
#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

// The four OSMesa entry points fiatlux calls, from the library opened on first use.
struct OSMesaApi {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
};

template <typename F>
void resolve(void* library, const char* name, F& out, std::string& missing) {
  out = reinterpret_cast<F>(dlsym(library, name));
  if (out == nullptr) missing += (missing.empty() ? "" : ", ") + std::string(name);
}

// Opened once per process and never closed (contexts may outlive any one backend's destructor
// order, and Mesa does not support unloading).
const OSMesaApi* osmesa_api(std::string& why) {
  static std::once_flag once;
  static OSMesaApi api;
  static bool ok = false;
  static std::string error;
  std::call_once(once, [] {
    void* library = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((library = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
    if (library == nullptr) {
      const char* e = dlerror();
      error = "OSMesa: cannot open libOSMesa.so.8 (" + std::string(e ? e : "not found") +
              "); install libosmesa6";
      return;
    }
    std::string missing;
    resolve(library, "OSMesaCreateContextAttribs", api.create, missing);
    resolve(library, "OSMesaMakeCurrent", api.make_current, missing);
    resolve(library, "OSMesaDestroyContext", api.destroy, missing);
    resolve(library, "OSMesaGetProcAddress", api.get_proc, missing);
    if (!missing.empty()) {
      error = "OSMesa: libOSMesa lacks " + missing;
      return;
    }
    ok = true;
  });
  why = error;
  return ok ? &api : nullptr;
}

GlProc load_osmesa_proc(const char* name) {
  std::string why;
  const OSMesaApi* api = osmesa_api(why);
  return api ? reinterpret_cast<GlProc>(api->get_proc(name)) : nullptr;
}

class OSMesaBackend final : public GlBackend {
 public:
  OSMesaBackend(const OSMesaApi& api, OSMesaContext context) : api_(api), context_(context) {}
  ~OSMesaBackend() override {
    shutdown_gl();
    api_.destroy(context_);
  }

  Status start(ContextApi context_api) {
    RendererInfo base;
    base.backend = "osmesa";
    base.api = context_api;
    return init_gl(std::move(base), "OSMesa", load_osmesa_proc);
  }

 protected:
  Status make_current() override {
    // OSMesa needs a colour buffer to make a context current. We never draw to it (draws go to
    // framebuffer objects), so one pixel is enough.
    if (api_.make_current(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1)) return ok_status();
    return make_error(ErrorKind::Unavailable, "OSMesa: OSMesaMakeCurrent failed");
  }
  void release_current() override {
    // A NULL context and buffer release the current context (Mesa's osmesa.c).
    api_.make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }

 private:
  const OSMesaApi& api_;
  OSMesaContext context_;
  alignas(4) unsigned char buffer_[4] = {0, 0, 0, 0};
};

}  // namespace

Expected<std::unique_ptr<RenderBackend>> create_osmesa(ContextApi context_api) {
  if (context_api == ContextApi::ES) {
    return make_error(ErrorKind::Unavailable,
                      "OSMesa gives no OpenGL ES context (GLSL ES needs one): use --backend egl");
  }
  const bool compat = context_api == ContextApi::Compatibility;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         compat ? OSMESA_COMPAT_PROFILE : OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  std::string why;
  const OSMesaApi* api = osmesa_api(why);
  if (api == nullptr) return make_error(ErrorKind::Unavailable, why);
  OSMesaContext context = api->create(attribs, nullptr);
  if (context == nullptr) {
    return make_error(ErrorKind::Unavailable,
                      std::string("OSMesa: OSMesaCreateContextAttribs failed for an ") +
                          context_api_words(context_api) + " context");
  }
  auto backend = std::make_unique<OSMesaBackend>(*api, context);
  Status s = backend->start(context_api);
  if (!s) return s.error();
  return std::unique_ptr<RenderBackend>(std::move(backend));
}

}  // namespace fiatlux::gl
