#include "engine/render/null_renderer.h"

#include <algorithm>
#include <cmath>

#include "engine/core/config_error.h"

namespace slip {

int NullRenderer::AddMesh(const RenderMesh& mesh) {
  triangles_.push_back(mesh.triangle_count());
  return static_cast<int>(triangles_.size()) - 1;
}

void NullRenderer::Draw(const RenderView& view, const std::vector<DrawItem>& items) {
  last_view_ = view;
  last_items_ = items.size();
  last_triangles_ = 0;
  for (const DrawItem& item : items) {
    if (item.mesh < 0 || item.mesh >= mesh_count())
      ThrowConfigError({"renderer", 0, "mesh", std::to_string(item.mesh)}, "not uploaded", "AddMesh first");
    last_triangles_ += triangles_[item.mesh];
  }
}

void NullRenderer::ReadPixels(Image& out) {
  // the background gradient, as the GL backend clears it
  out = Image(last_view_.width, last_view_.height);
  for (int y = 0; y < out.height; ++y) {
    const float t = out.height > 1 ? static_cast<float>(y) / static_cast<float>(out.height - 1) : 0.0f;
    const Eigen::Vector3f c = (1.0f - t) * last_view_.background_top + t * last_view_.background_bottom;
    for (int x = 0; x < out.width; ++x) {
      uint8_t* p = out.At(x, y);
      for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(255.0f * std::clamp(c[k], 0.0f, 1.0f)));
      p[3] = 255;
    }
  }
}

}  // namespace slip
