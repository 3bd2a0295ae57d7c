#include "engine/render/glfw_window.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include "engine/core/config_error.h"
#include "engine/render/internal/gl_renderer.h"

namespace slip {
namespace {

std::string g_glfw_error;

void OnGlfwError(int, const char* description) { g_glfw_error = description ? description : "unknown"; }

GLFWwindow* Handle(void* w) { return static_cast<GLFWwindow*>(w); }

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title, bool visible) {
  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit())
    ThrowConfigError({"display", 0, "", ""}, "cannot open a window: " + g_glfw_error,
                     "set DISPLAY, or run under `xvfb-run -a`");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the renderer antialiases in its own framebuffer
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w) {
    glfwTerminate();
    ThrowConfigError({"display", 0, "", ""}, "cannot open a window: " + g_glfw_error,
                     "the viewer needs OpenGL 3.3 core; under `xvfb-run -a` Mesa's llvmpipe provides it");
  }
  window_ = w;
  glfwMakeContextCurrent(w);
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(Handle(window_));
  glfwTerminate();
}

std::unique_ptr<Renderer> GlfwWindow::CreateRenderer(int samples) {
  MakeCurrent();
  return std::make_unique<internal::GlRenderer>(false, samples, "GLFW window");
}

void GlfwWindow::MakeCurrent() { glfwMakeContextCurrent(Handle(window_)); }
void GlfwWindow::SwapBuffers() { glfwSwapBuffers(Handle(window_)); }
void GlfwWindow::PollEvents() { glfwPollEvents(); }
void GlfwWindow::SetVsync(bool on) { glfwSwapInterval(on ? 1 : 0); }
bool GlfwWindow::ShouldClose() const { return glfwWindowShouldClose(Handle(window_)) != 0; }
void GlfwWindow::RequestClose() { glfwSetWindowShouldClose(Handle(window_), GLFW_TRUE); }
void GlfwWindow::SetTitle(const std::string& title) { glfwSetWindowTitle(Handle(window_), title.c_str()); }
void GlfwWindow::FramebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(Handle(window_), width, height);
}

}  // namespace slip
