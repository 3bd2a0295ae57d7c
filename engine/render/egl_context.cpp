#include "engine/render/internal/egl_context.h"

#include <cstdlib>
#include <cstring>
#include <vector>

namespace slip::internal {
namespace {

bool HasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string Hex(EGLint e) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%04x", static_cast<unsigned>(e));
  return buf;
}

}  // namespace

bool EglContext::Init(EGLDisplay display, const std::string& platform, std::string* error) {
  // initialise, pick a config (or none), create a 3.3 core context, make it current
  auto fail = [&](const std::string& what) {
    *error += (error->empty() ? "" : "; ") + platform + ": " + what + " (EGL error " + Hex(eglGetError()) + ")";
    return false;
  };
  if (display == EGL_NO_DISPLAY) return fail("no display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return fail("eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("no desktop OpenGL API");
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  // SLIPSIM_EGL_PBUFFER=1 takes the pbuffer path even where a context needs no surface (to test it)
  const bool surfaceless = HasExtension(extensions, "EGL_KHR_surfaceless_context") && !std::getenv("SLIPSIM_EGL_PBUFFER");
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count < 1) {
    if (!HasExtension(extensions, "EGL_KHR_no_config_context") || !surfaceless) return fail("no pbuffer config");
    config = nullptr;  // EGL_NO_CONFIG_KHR
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context");
  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
    if (surface == EGL_NO_SURFACE) {
      eglDestroyContext(display, context);
      return fail("no pbuffer");
    }
  }
  if (!eglMakeCurrent(display, surface, surface, context)) {
    eglDestroyContext(display, context);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    return fail("eglMakeCurrent failed");
  }
  display_ = display;
  context_ = context;
  surface_ = surface;
  platform_ = platform + (surfaceless ? "" : " pbuffer");
  return true;
}

std::unique_ptr<EglContext> EglContext::Create(std::string* error) {
  error->clear();
  const char* forced = std::getenv("SLIPSIM_EGL_PLATFORM");
  const std::string only = forced ? forced : "";
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::unique_ptr<EglContext> c(new EglContext());

  // EGL devices, hardware ones first (Mesa marks its software device EGL_MESA_device_software)
  std::vector<EGLDeviceEXT> hardware, software;
  if (HasExtension(client, "EGL_EXT_device_enumeration") && HasExtension(client, "EGL_EXT_platform_device")) {
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (eglQueryDevicesEXT(16, devices, &n))
      for (int i = 0; i < n; ++i) {
        const char* ext = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        (HasExtension(ext, "EGL_MESA_device_software") ? software : hardware).push_back(devices[i]);
      }
  }
  auto try_devices = [&](const std::vector<EGLDeviceEXT>& list, const char* kind) {
    for (size_t i = 0; i < list.size(); ++i)
      if (c->Init(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, list[i], nullptr),
                  std::string("EGL device ") + std::to_string(i) + " (" + kind + ")", error))
        return true;
    return false;
  };
  if ((only.empty() || only == "device") && try_devices(hardware, "hardware")) return c;
  if ((only.empty() || only == "surfaceless") && HasExtension(client, "EGL_MESA_platform_surfaceless") &&
      c->Init(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
              "EGL surfaceless", error))
    return c;
  if ((only.empty() || only == "device") && try_devices(software, "software")) return c;
  if ((only.empty() || only == "default") && c->Init(eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display", error))
    return c;
  if (error->empty()) *error = "no EGL platform" + (only.empty() ? std::string() : " named '" + only + "'");
  return nullptr;
}

EglContext::~EglContext() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  eglDestroyContext(display_, context_);
  // no eglTerminate: EGL displays are per process, another context may still use this one
}

void EglContext::MakeCurrent() const { eglMakeCurrent(display_, surface_, surface_, context_); }

}  // namespace slip::internal
