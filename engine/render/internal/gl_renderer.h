#pragma once
// The OpenGL 3.3 core backend (private to engine/render). Needs a current context (EGL or GLFW),
// loaded through libepoxy. Draws the scene into its own framebuffer (multisampled when asked), then
// presents it into an output framebuffer (offscreen: read back with ReadPixels) or the context's
// default framebuffer (a window, where the HUD goes on top).

#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "engine/render/renderer.h"

namespace slip::internal {

class GlRenderer final : public Renderer {
 public:
  /// offscreen: no window (read back with ReadPixels); samples: MSAA samples (0 or 1 = none);
  /// context: what made the context (appended to Describe()). Throws ConfigError when the context is older than 3.3 core.
  GlRenderer(bool offscreen, int samples, const std::string& context);
  ~GlRenderer() override;

  std::string Describe() const override { return describe_; }
  int AddMesh(const RenderMesh& mesh) override;
  void Draw(const RenderView& view, const std::vector<DrawItem>& items) override;
  void ReadPixels(Image& out) override;

 private:
  struct Mesh {
    GLuint vao = 0, vbo[2] = {0, 0}, ebo = 0;
    GLsizei count = 0;
  };
  struct Program {
    GLuint id = 0;
    GLint model = -1, normal = -1, view_proj = -1, colour = -1, light = -1, eye = -1, floor = -1, cell = -1,
          top = -1, bottom = -1;
  };
  void ResizeTargets(int width, int height);
  void DeleteTargets();
  void Present();
  void DrawMeshes(const Program& p, const std::vector<DrawItem>& items, bool blended_pass);

  bool offscreen_;
  int samples_;
  std::string describe_;
  std::vector<Mesh> meshes_;
  Program lit_, shadow_, floor_, background_;
  GLuint empty_vao_ = 0, floor_vao_ = 0, floor_vbo_ = 0;
  // scene target (fbo_, multisampled or not) and its resolved output (resolve_fbo_, MSAA only)
  GLuint fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0, resolve_fbo_ = 0, resolve_rb_ = 0;
  int target_w_ = 0, target_h_ = 0;
};

}  // namespace slip::internal
