#pragma once
// A desktop window with an OpenGL 3.3 core context (GLFW). No GLFW type in this header:
// native_handle() is the GLFWwindow* for code that drives GLFW itself (the viewer's ImGui backend).

#include <memory>
#include <string>

#include "engine/render/renderer.h"

namespace slip {

class GlfwWindow {
 public:
  /// Opens the window (hidden if !visible) and makes its context current. Throws ConfigError
  /// "display: cannot open a window: <reason>" without a display (run under `xvfb-run -a`).
  GlfwWindow(int width, int height, const std::string& title, bool visible = true);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  /// A renderer drawing into this window's back buffer (the context must be current); `samples`
  /// MSAA samples (0 or 1 = none).
  std::unique_ptr<Renderer> CreateRenderer(int samples);

  void MakeCurrent();
  void SwapBuffers();
  void PollEvents();
  void SetVsync(bool on);
  bool ShouldClose() const;
  void RequestClose();
  void SetTitle(const std::string& title);
  void FramebufferSize(int* width, int* height) const;   // [px]
  void* native_handle() const { return window_; }

 private:
  void* window_ = nullptr;
};

}  // namespace slip
