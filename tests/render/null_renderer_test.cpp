#include "engine/render/null_renderer.h"

#include <gtest/gtest.h>

#include "engine/core/config_error.h"
#include "engine/render/render_primitives.h"

namespace slip {
namespace {

TEST(NullRenderer, CountsWhatItDrawsAndFillsTheBackground) {
  NullRenderer r;
  const int box = r.AddMesh(BoxRenderMesh(Eigen::Vector3d::Ones()));
  const int sphere = r.AddMesh(SphereRenderMesh(1.0, 8, 4));
  EXPECT_EQ(r.mesh_count(), 2);
  std::vector<DrawItem> items(3);
  items[0].mesh = box;
  items[1].mesh = box;
  items[2].mesh = sphere;
  RenderView view;
  view.width = 32;
  view.height = 16;
  view.background_top = Eigen::Vector3f(1, 0, 0);
  view.background_bottom = Eigen::Vector3f(0, 0, 1);
  r.Draw(view, items);
  EXPECT_EQ(r.last_item_count(), 3u);
  EXPECT_EQ(r.last_triangle_count(), 12u + 12u + 8u * 4u * 2u);
  Image image;
  r.ReadPixels(image);
  ASSERT_EQ(image.width, 32);
  ASSERT_EQ(image.height, 16);
  EXPECT_EQ(image.At(0, 0)[0], 255);
  EXPECT_EQ(image.At(0, 15)[2], 255);
}

TEST(NullRenderer, RejectsAnItemWithoutAMesh) {
  NullRenderer r;
  std::vector<DrawItem> items(1);
  EXPECT_THROW(r.Draw(RenderView(), items), ConfigError);
}

TEST(HeadlessRenderer, NullByNameAndBadNamesRejected) {
  EXPECT_EQ(CreateHeadlessRenderer("null", 64, 32)->Describe(), "null (no drawing)");
  EXPECT_THROW(CreateHeadlessRenderer("vulkan", 64, 32), ConfigError);
  EXPECT_THROW(CreateHeadlessRenderer("null", 0, 32), ConfigError);
}

}  // namespace
}  // namespace slip
