// EGL backends: the Mesa surfaceless platform (BackendKind::Egl) and the device platform
// (BackendKind::EglDevice, for GPU machines; Mesa also lists a software device). Both create a
// desktop GL 3.3 core context without a surface; drawing goes to framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "gl/internal/factories.h"
#include "gl/internal/gl_backend.h"

namespace fiatlux::gl {
namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(e));
      return buf;
    }
  }
}

Error unavailable(const std::string& what) {
  return make_error(ErrorKind::Unavailable, "EGL: " + what);
}

// `call` failed: "EGL: eglInitialize failed on the surfaceless platform (EGL_NOT_INITIALIZED)".
Error egl_failed(const std::string& call, const std::string& where) {
  return unavailable(call + " failed on " + where + " (" + egl_error_name(eglGetError()) + ")");
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

template <typename Fn>
Fn egl_proc(const char* name) {
  return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

// EGL displays are per process: eglGetPlatformDisplay returns the same handle to every caller,
// and eglTerminate would pull it from under another backend on it. Count the users instead, and
// initialise and terminate under the same lock as the count, so that a backend made on one
// thread while another's creation fails on a second thread never sees its display terminated
// between its eglInitialize and its count.
std::mutex g_displays_mutex;
std::map<EGLDisplay, int> g_display_users;

bool initialize_display(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(g_displays_mutex);
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) return false;
  ++g_display_users[d];
  return true;
}

void release_display(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(g_displays_mutex);
  auto it = g_display_users.find(d);
  if (it == g_display_users.end() || --it->second > 0) return;
  g_display_users.erase(it);
  eglTerminate(d);
}

// Initialises `display` and creates a context of `api` on it (3.3 core, 3.3 compatibility or
// ES 3.0, each the least it accepts: Mesa gives its highest); `where` names it in errors.
Expected<EGLContext> create_context(EGLDisplay display, ContextApi api, const std::string& where) {
  if (!initialize_display(display)) return egl_failed("eglInitialize", where);
  auto fail = [&](Error e) -> Expected<EGLContext> {
    release_display(display);
    return e;
  };
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
    return fail(unavailable("no EGL_KHR_surfaceless_context on " + where));
  }
  const bool es = api == ContextApi::ES;
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) {
    return fail(
        egl_failed(es ? "eglBindAPI(EGL_OPENGL_ES_API)" : "eglBindAPI(EGL_OPENGL_API)", where));
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(ext, "EGL_KHR_no_config_context") &&
      !has_extension(ext, "EGL_MESA_configless_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT_KHR : EGL_OPENGL_BIT,
                           EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(display, want, &config, 1, &n) || n < 1) {
      return fail(
          unavailable(std::string("no EGL config for ") + context_api_words(api) + " on " + where));
    }
  }
  const EGLint profile = api == ContextApi::Compatibility
                             ? EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT
                             : EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT;
  const EGLint desktop[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            profile,
                            EGL_NONE};
  const EGLint gles[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, es ? gles : desktop);
  if (ctx == EGL_NO_CONTEXT) {
    return fail(
        egl_failed(std::string("eglCreateContext (") + context_api_words(api) + ")", where));
  }
  return ctx;
}

class EglBackend final : public GlBackend {
 public:
  EglBackend(EGLDisplay display, EGLContext context, std::string where)
      : display_(display), context_(context), where_(std::move(where)) {}
  ~EglBackend() override {
    shutdown_gl();
    eglDestroyContext(display_, context_);
    release_display(display_);
  }

  Status start(RendererInfo base) { return init_gl(std::move(base), "EGL", eglGetProcAddress); }

 protected:
  Status make_current() override {
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return ok_status();
    return egl_failed("eglMakeCurrent", where_);
  }
  void release_current() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string where_;
};

Expected<std::unique_ptr<RenderBackend>> start(EGLDisplay display, EGLContext context,
                                               const std::string& where, RendererInfo base) {
  auto backend = std::make_unique<EglBackend>(display, context, where);
  Status s = backend->start(std::move(base));
  if (!s) return s.error();  // the destructor releases context and display
  return std::unique_ptr<RenderBackend>(std::move(backend));
}

const char* client_extensions() {
  // NULL without EGL_EXT_client_extensions; eglGetError must then be cleared.
  const char* ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (ext == nullptr) eglGetError();
  return ext;
}

}  // namespace

Expected<std::unique_ptr<RenderBackend>> create_egl_surfaceless(ContextApi api) {
  const std::string where = "the surfaceless platform";
  const char* client = client_extensions();
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
    return unavailable(
        "the surfaceless platform is not offered (no EGL_MESA_platform_surfaceless)");
  }
  auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_display == nullptr) return unavailable("no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, nullptr, nullptr);
  if (display == EGL_NO_DISPLAY) return egl_failed("eglGetPlatformDisplayEXT", where);
  Expected<EGLContext> ctx = create_context(display, api, where);
  if (!ctx) return ctx.error();
  RendererInfo base;
  base.backend = "egl";
  base.api = api;
  return start(display, *ctx, where, std::move(base));
}

Expected<std::unique_ptr<RenderBackend>> create_egl_device(ContextApi api) {
  const char* client = client_extensions();
  if (!has_extension(client, "EGL_EXT_platform_device") ||
      !(has_extension(client, "EGL_EXT_device_enumeration") ||
        has_extension(client, "EGL_EXT_device_base"))) {
    return unavailable(
        "the device platform is not offered (no EGL_EXT_platform_device or "
        "EGL_EXT_device_enumeration)");
  }
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!query_devices || !query_string || !get_display) {
    return unavailable("the device platform's entry points are missing");
  }
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count)) {
    return egl_failed("eglQueryDevicesEXT", "the device platform");
  }
  if (count <= 0) return unavailable("eglQueryDevicesEXT lists no devices");
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (!query_devices(count, devices.data(), &count)) {
    return egl_failed("eglQueryDevicesEXT", "the device platform");
  }
  std::string reasons;
  for (EGLint i = 0; i < count; ++i) {
    EGLDeviceEXT dev = devices[static_cast<size_t>(i)];
    std::string name;
    const char* dev_ext = query_string(dev, EGL_EXTENSIONS);
    if (has_extension(dev_ext, "EGL_EXT_device_drm")) {
      const char* file = query_string(dev, EGL_DRM_DEVICE_FILE_EXT);
      if (file != nullptr) name = file;
    }
    if (name.empty() && has_extension(dev_ext, "EGL_MESA_device_software")) name = "software";
    if (name.empty()) name = "device " + std::to_string(i);
    const std::string where = "EGL device " + std::to_string(i) + " (" + name + ")";
    EGLDisplay display = get_display(EGL_PLATFORM_DEVICE_EXT, dev, nullptr);
    Expected<EGLContext> ctx =
        display == EGL_NO_DISPLAY
            ? Expected<EGLContext>(egl_failed("eglGetPlatformDisplayEXT", where))
            : create_context(display, api, where);
    if (ctx) {
      RendererInfo base;
      base.backend = "egl-device";
      base.api = api;
      base.device = name;
      Expected<std::unique_ptr<RenderBackend>> b = start(display, *ctx, where, std::move(base));
      if (b) return b;
      ctx = b.error();
    }
    std::string reason = ctx.error().message;
    if (reason.rfind("EGL: ", 0) == 0) reason.erase(0, 5);
    reasons += (reasons.empty() ? "" : "; ") + reason;
  }
  return make_error(ErrorKind::Unavailable, std::string("EGL: no device gave an ") +
                                                context_api_words(api) + " context: " + reasons);
}

}  // namespace fiatlux::gl
