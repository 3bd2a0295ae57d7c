#pragma once
// The null backend: counts what it is given and fills frames with the background colour.

#include "engine/render/renderer.h"

namespace slip {

class NullRenderer final : public Renderer {
 public:
  std::string Describe() const override { return "null (no drawing)"; }
  int AddMesh(const RenderMesh& mesh) override;
  void Draw(const RenderView& view, const std::vector<DrawItem>& items) override;
  void ReadPixels(Image& out) override;

  int mesh_count() const { return static_cast<int>(triangles_.size()); }
  size_t last_item_count() const { return last_items_; }
  size_t last_triangle_count() const { return last_triangles_; }

 private:
  std::vector<size_t> triangles_;   // per uploaded mesh
  size_t last_items_ = 0, last_triangles_ = 0;
  RenderView last_view_;
};

}  // namespace slip
