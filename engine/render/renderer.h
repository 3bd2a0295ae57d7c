#pragma once
// The drawing interface every backend implements: meshes are uploaded once, then each frame is a
// view plus draw items. Backends: OpenGL 3.3 core (into a window or a headless EGL context) and
// null (draws nothing, fills the background; keeps headless builds and tests free of GL).

#include <memory>
#include <string>
#include <vector>

#include "engine/render/image.h"
#include "engine/render/render_scene.h"

namespace slip {

class Renderer {
 public:
  virtual ~Renderer() = default;
  /// e.g. "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), EGL surfaceless".
  virtual std::string Describe() const = 0;
  /// Uploads a mesh; returns its id for DrawItem::mesh.
  virtual int AddMesh(const RenderMesh& mesh) = 0;
  /// Draws one frame of view.width x view.height (opaque items first, then blended ones).
  virtual void Draw(const RenderView& view, const std::vector<DrawItem>& items) = 0;
  /// The last drawn frame, top row first (resized to the view).
  virtual void ReadPixels(Image& out) = 0;
};

/// Headless backends by name: "egl" (OpenGL through EGL: surfaceless Mesa, an EGL device, or a
/// pbuffer; works with llvmpipe on a CPU-only machine), "null", or "auto" (egl if it starts, else
/// null with a warning on stderr). `samples`: MSAA samples (0 or 1 = none; on Mesa llvmpipe 4
/// samples cost about 3x the frame).
/// Throws ConfigError "render backend 'x': problem" when the named backend cannot start.
std::unique_ptr<Renderer> CreateHeadlessRenderer(const std::string& backend, int width, int height, int samples = 0);

/// Whether this build has the OpenGL backends (the CMake option SLIP_RENDER_GL).
bool RenderBuiltWithGl();

}  // namespace slip
