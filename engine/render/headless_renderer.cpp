#include <cstdio>

#include "engine/core/config_error.h"
#include "engine/render/null_renderer.h"
#include "engine/render/renderer.h"

#ifdef SLIP_RENDER_GL
#include "engine/render/internal/egl_context.h"
#include "engine/render/internal/gl_renderer.h"
#endif

namespace slip {
namespace {

#ifdef SLIP_RENDER_GL
// the GL renderer with the EGL context it needs: the context is current around every call
class EglRenderer final : public Renderer {
 public:
  EglRenderer(std::unique_ptr<internal::EglContext> context, int samples)
      : context_(std::move(context)), gl_(std::make_unique<internal::GlRenderer>(true, samples, context_->platform())) {}
  ~EglRenderer() override {
    context_->MakeCurrent();
    gl_.reset();
  }
  std::string Describe() const override { return gl_->Describe(); }
  int AddMesh(const RenderMesh& mesh) override {
    context_->MakeCurrent();
    return gl_->AddMesh(mesh);
  }
  void Draw(const RenderView& view, const std::vector<DrawItem>& items) override {
    context_->MakeCurrent();
    gl_->Draw(view, items);
  }
  void ReadPixels(Image& out) override {
    context_->MakeCurrent();
    gl_->ReadPixels(out);
  }

 private:
  std::unique_ptr<internal::EglContext> context_;
  std::unique_ptr<internal::GlRenderer> gl_;
};
#endif

}  // namespace

bool RenderBuiltWithGl() {
#ifdef SLIP_RENDER_GL
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Renderer> CreateHeadlessRenderer(const std::string& backend, int width, int height, int samples) {
  const ErrorSite site{"render backend '" + backend + "'", 0, "", ""};
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    ThrowConfigError(site, "bad frame size " + std::to_string(width) + "x" + std::to_string(height),
                     "give 1..16384 pixels each way");
  if (backend == "null") return std::make_unique<NullRenderer>();
  if (backend != "egl" && backend != "auto") ThrowConfigError(site, "unknown backend", "use egl, null or auto");
#ifdef SLIP_RENDER_GL
  std::string error;
  auto context = internal::EglContext::Create(&error);
  if (context) return std::make_unique<EglRenderer>(std::move(context), samples);
  if (backend == "egl")
    ThrowConfigError(site, "no headless OpenGL context: " + error,
                     "install Mesa's EGL (libegl-mesa0) or set LIBGL_ALWAYS_SOFTWARE=1 for llvmpipe");
  std::fprintf(stderr, "warning: no headless OpenGL context (%s): using the null renderer\n", error.c_str());
#else
  if (backend == "egl") ThrowConfigError(site, "this build has no OpenGL", "configure with -DSLIP_RENDER_GL=ON");
#endif
  return std::make_unique<NullRenderer>();
}

}  // namespace slip
