#pragma once
// A headless OpenGL 3.3 core context through EGL (private to engine/render). Tries, in order: a
// hardware EGL device (EGL_EXT_platform_device, e.g. a GPU without X), Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless: llvmpipe on a CPU-only machine), any EGL device, then the default
// display. Contexts are made current without a surface where EGL_KHR_surfaceless_context allows,
// else with a 16x16 pbuffer. SLIPSIM_EGL_PLATFORM=device|surfaceless|default forces a platform,
// SLIPSIM_EGL_PBUFFER=1 the pbuffer.

#include <epoxy/egl.h>

#include <memory>
#include <string>

namespace slip::internal {

class EglContext {
 public:
  /// nullptr and a reason (every attempt's) in *error when no platform gives a context.
  static std::unique_ptr<EglContext> Create(std::string* error);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void MakeCurrent() const;
  const std::string& platform() const { return platform_; }   // "EGL surfaceless", ...

 private:
  EglContext() = default;
  bool Init(EGLDisplay display, const std::string& platform, std::string* error);

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  std::string platform_;
};

}  // namespace slip::internal
